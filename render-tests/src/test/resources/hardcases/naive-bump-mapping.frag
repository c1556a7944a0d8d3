#version 450
// Bump mapping as commonly written by hand, with no guards (the unguarded side of the hard cases'
// degenerate-tangent-frame renders). Same interface as `weaver weave
// examples/bump-mapping/bump-mapping.tree --profile vulkan`.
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
    vec3 H = normalize(L - normalize(vIncoming_w));
    float NdotL = dot(N, L);
    vec3 specular = NdotL > 0.0 ? specularColor * pow(max(dot(N, H), 0.0), shininess) : vec3(0.0);
    fragColor = vec4(lightColor * (diffuseColor * max(NdotL, 0.0) + specular), 1.0);
}
