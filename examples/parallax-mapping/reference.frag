#version 450
// Parallax (occlusion) mapping, written by hand (space-free paper, Table 2): the view ray is
// marched through the height field in 32 layers, then lit by Blinn-Phong in world space. Same
// interface as `weaver weave parallax-mapping.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    float bumpScale;
    mat4 matNorO2W;
    vec3 lightPos_w;
    float shininess;
    vec3 specularColor;
    vec3 lightColor;
};

layout(set = 0, binding = 2) uniform sampler2D heightTex;
layout(set = 0, binding = 3) uniform sampler2D normalMap;
layout(set = 0, binding = 4) uniform sampler2D diffuseTex;

layout(location = 0) in vec3 vIncoming_w;
layout(location = 1) in vec3 vVew_t;
layout(location = 2) in vec2 texCoo;
layout(location = 3) in vec3 tan;
layout(location = 4) in vec3 bin;
layout(location = 5) in vec3 nor;
layout(location = 6) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

const int LAYERS = 32;

void main() {
    // March down from the surface (depth 0) to depth 1 (height 0); every layer is sampled so
    // derivatives stay defined; interpolate between the last layer above and the first below.
    vec3 V_t = normalize(vVew_t);
    vec2 shift = V_t.xy / max(V_t.z, 0.1) * bumpScale / float(LAYERS);
    vec2 uv = texCoo, prevUv = texCoo;
    float prevGap = 0.0;
    bool hit = false;
    for (int i = 0; i <= LAYERS; i++) {
        vec2 at = texCoo - shift * float(i);
        float gap = 1.0 - texture(heightTex, at).a - float(i) / float(LAYERS);
        if (!hit && gap <= 0.0) {
            uv = mix(prevUv, at, i == 0 ? 1.0 : prevGap / (prevGap - gap));
            hit = true;
        }
        prevUv = at;
        prevGap = gap;
    }
    vec3 N_t = texture(normalMap, uv).xyz * 2.0 - 1.0;
    vec3 N = normalize((matNorO2W * vec4(mat3(tan, bin, nor) * N_t, 0.0)).xyz);
    vec3 albedo = texture(diffuseTex, uv).rgb;
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 H = L - normalize(vIncoming_w);
    H = dot(H, H) > 1.0e-12 ? H * inversesqrt(dot(H, H)) : N;
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(N, H), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    fragColor = vec4(lightColor * (albedo * max(NdotL, 0.0) + specular), 1.0);
}
