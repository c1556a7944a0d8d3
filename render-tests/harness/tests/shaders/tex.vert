#version 450
layout(location = 0) in vec3 in_position;
layout(location = 3) in vec2 in_uv;
layout(location = 0) out vec2 v_uv;
void main() {
    v_uv = in_uv;
    gl_Position = vec4(in_position, 1.0);
}
