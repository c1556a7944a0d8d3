#version 450
// std140 layout with vec3+float packing, a float array (stride 16) and a mat3.
layout(std140, binding = 1) uniform FS {
    vec4 tint;
    vec3 weights;
    float bias;
    float arr[3];
    mat3 m;
} fs;
layout(location = 0) in vec4 v_attr;
layout(location = 0) out vec4 out_color;
void main() {
    out_color = vec4(fs.tint.rgb * fs.weights + vec3(fs.arr[2]) + fs.m[1] + v_attr.xyz * 0.5,
                     fs.tint.a + fs.bias + v_attr.w * 0.25);
}
