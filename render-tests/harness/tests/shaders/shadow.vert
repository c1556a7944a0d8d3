#version 450
layout(location = 0) in vec3 in_position;
layout(std140, binding = 0) uniform Light { mat4 light; } u;
void main() { gl_Position = u.light * vec4(in_position, 1.0); }
