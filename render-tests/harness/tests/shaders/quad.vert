#version 450
// Reads only the position, so only attribute 0 may be bound.
layout(location = 0) in vec3 in_position;
void main() { gl_Position = vec4(in_position, 1.0); }
