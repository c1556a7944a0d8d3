#version 450
// Bump mapping, written by hand (space-free paper, Listing 3): a tangent-space normal map, lit by
// Blinn-Phong in world space. Same interface as `weaver weave bump-mapping.tree --profile vulkan`,
// so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    float shininess;
    vec3 specularColor;
    vec3 lightColor;
};

layout(set = 0, binding = 2) uniform sampler2D normalMap;

layout(location = 0) in vec3 vIncoming_w;
layout(location = 1) in vec2 texCoo;
layout(location = 2) in vec3 tan;
layout(location = 3) in vec3 bin;
layout(location = 4) in vec3 nor;
layout(location = 5) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N_t = texture(normalMap, texCoo).xyz * 2.0 - 1.0;
    vec3 N = normalize((matNorO2W * vec4(mat3(tan, bin, nor) * N_t, 0.0)).xyz);
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 H = L - normalize(vIncoming_w);
    H = dot(H, H) > 1.0e-12 ? H * inversesqrt(dot(H, H)) : N;
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(N, H), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    fragColor = vec4(lightColor * (diffuseColor * max(NdotL, 0.0) + specular), 1.0);
}
