#version 450
// Parallax mapping, texture mapping and Phong illumination, written by hand (AST paper,
// Figure 5). Same interface as `weaver weave parallax-phong.tree --profile vulkan`, so one scene
// drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    float bumpBias;
    float bumpScale;
    mat4 matNorO2W;
    vec3 ambientColor;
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

void main() {
    // Parallax mapping with offset limiting: shift along the view by the biased, scaled height.
    float height = (texture(heightTex, texCoo).a + bumpBias) * bumpScale;
    vec2 uv = height * normalize(vVew_t).xy + texCoo;
    vec3 N_t = texture(normalMap, uv).xyz * 2.0 - 1.0;
    vec3 N = normalize((matNorO2W * vec4(mat3(tan, bin, nor) * N_t, 0.0)).xyz);
    vec3 albedo = texture(diffuseTex, uv).rgb;
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 V = -normalize(vIncoming_w);
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(reflect(-L, N), V), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    vec3 direct = lightColor * (albedo * max(NdotL, 0.0) + specular);
    fragColor = vec4(direct + ambientColor * albedo, 1.0);
}
