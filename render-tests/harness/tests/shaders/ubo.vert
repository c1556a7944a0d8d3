#version 450
// Reads all four attributes and a std140 block at binding 0.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(std140, binding = 0) uniform VS {
    mat4 mvp;
    vec3 offset;
    float scale;
} vs;
layout(location = 0) out vec4 v_attr;
void main() {
    v_attr = vec4(in_normal + vec3(in_uv * 0.0, 0.0), in_tangent.w);
    gl_Position = vs.mvp * vec4(in_position * vs.scale + vs.offset, 1.0);
}
