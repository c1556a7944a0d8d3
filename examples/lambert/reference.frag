#version 450
// Lambert, written by hand (space-free paper, Listing 1, in world space). Same interface as
// `weaver weave lambert.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    vec3 lightColor;
};

layout(location = 0) in vec3 nor;
layout(location = 1) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    vec3 L = normalize(lightPos_w - vPosition_w);
    fragColor = vec4(diffuseColor * lightColor * max(dot(N, L), 0.0), 1.0);
}
