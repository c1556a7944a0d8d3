#version 450
layout(binding = 3) uniform samplerCube env;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
const vec3 dirs[6] = vec3[](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0),
                            vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1));
// Six vertical strips, each looking straight at one face's centre.
void main() {
    int strip = clamp(int(v_uv.x * 6.0), 0, 5);
    out_color = texture(env, dirs[strip]);
}
