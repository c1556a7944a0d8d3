#version 450
layout(binding = 2) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
// uv * 2 tiles the texture twice, which exercises REPEAT addressing.
void main() { out_color = texture(tex, v_uv * 2.0); }
