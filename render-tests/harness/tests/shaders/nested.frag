#version 450
// A uniform block with a nested array: fuzz_test.py's regress_uniform_extent_overflow
// patches its lengths and strides until the block's extent overflows 64 bits.
layout(std140, binding = 1) uniform FS {
    float a[3][3]; // inner ArrayStride 16, outer 48: 132 bytes are read
} fs;
layout(location = 0) out vec4 out_color;

void main()
{
    out_color = vec4(fs.a[2][2], fs.a[1][0], 0.0, 1.0);
}
