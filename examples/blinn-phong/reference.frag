#version 450
// Blinn-Phong, written by hand (space-free paper, Table 2). Same interface as
// `weaver weave blinn-phong.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    float shininess;
    vec3 specularColor;
    vec3 lightColor;
};

layout(location = 0) in vec3 nor;
layout(location = 1) in vec3 vIncoming_w;
layout(location = 2) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 H = L - normalize(vIncoming_w);
    H = dot(H, H) > 1.0e-12 ? H * inversesqrt(dot(H, H)) : N;
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(N, H), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    fragColor = vec4(lightColor * (diffuseColor * max(NdotL, 0.0) + specular), 1.0);
}
