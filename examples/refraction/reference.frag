#version 450
// Refraction, written by hand (space-free paper, Table 2): the view ray refracted through the
// surface looks up the environment; past the critical angle it is reflected instead. Same
// interface as `weaver weave refraction.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    float etaRatio;
};

layout(set = 0, binding = 2) uniform samplerCube evtCubeMap;

layout(location = 0) in vec3 vIncoming_w;
layout(location = 1) in vec3 nor;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 I = normalize(vIncoming_w);
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    float cosI = -dot(I, N);
    float cosT2 = 1.0 - etaRatio * etaRatio * (1.0 - cosI * cosI);
    vec3 T = cosT2 > 0.0 ? etaRatio * I + (etaRatio * cosI - sqrt(cosT2)) * N : reflect(I, N);
    fragColor = texture(evtCubeMap, T);
}
