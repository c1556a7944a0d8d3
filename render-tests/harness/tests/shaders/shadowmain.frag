#version 450
layout(binding = 2) uniform sampler2D shadow_map;
layout(location = 0) in vec4 v_light;
layout(location = 0) out vec4 out_color;
void main() {
    vec3 p = v_light.xyz / v_light.w;
    float nearest = texture(shadow_map, p.xy * 0.5 + 0.5).r;
    float lit = p.z <= nearest + 0.01 ? 1.0 : 0.25;
    out_color = vec4(lit, lit, lit, 1.0);
}
