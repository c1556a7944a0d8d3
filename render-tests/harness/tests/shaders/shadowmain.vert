#version 450
layout(location = 0) in vec3 in_position;
layout(std140, binding = 0) uniform VS { mat4 mvp; mat4 light; } vs;
layout(location = 0) out vec4 v_light;
void main() {
    v_light = vs.light * vec4(in_position, 1.0);
    gl_Position = vs.mvp * vec4(in_position, 1.0);
}
