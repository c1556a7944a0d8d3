#version 450
// Blinn-Phong as commonly written by hand, with no guards (the unguarded side of the hard cases'
// scene-scale renders): normalize() of every direction, normalize(L + V) for the half vector, pow
// of the unclamped cosine. Same interface as `weaver weave examples/blinn-phong/blinn-phong.tree
// --profile vulkan`.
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
    vec3 H = normalize(L - normalize(vIncoming_w));
    float NdotL = dot(N, L);
    vec3 specular = NdotL > 0.0 ? specularColor * pow(max(dot(N, H), 0.0), shininess) : vec3(0.0);
    fragColor = vec4(lightColor * (diffuseColor * max(NdotL, 0.0) + specular), 1.0);
}
