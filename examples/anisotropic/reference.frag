#version 450
// Anisotropic (Ward) specular with Lambertian diffuse, written by hand (AST paper, Figure 6).
// Same interface as `weaver weave anisotropic.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    mat4 matO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    float roughnessTan;
    float roughnessBin;
    vec3 specularColor;
    vec3 lightColor;
};

layout(location = 0) in vec3 nor;
layout(location = 1) in vec3 tan;
layout(location = 2) in vec3 bin;
layout(location = 3) in vec3 vIncoming_w;
layout(location = 4) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    vec3 T = normalize((matO2W * vec4(tan, 0.0)).xyz);
    vec3 B = normalize((matO2W * vec4(bin, 0.0)).xyz);
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 V = -normalize(vIncoming_w);
    float NdotL = dot(N, L), NdotV = dot(N, V);
    vec3 color = diffuseColor * lightColor * max(NdotL, 0.0);
    if (NdotL > 0.0 && NdotV > 0.0) {
        vec3 H = normalize(L + V);
        float aT = max(roughnessTan, 1.0e-3), aB = max(roughnessBin, 1.0e-3);
        float hT = dot(H, T) / aT, hB = dot(H, B) / aB, hN = dot(H, N);
        float lobe = exp(-(hT * hT + hB * hB) / max(hN * hN, 1.0e-8));
        float ward = lobe / (12.566371 * aT * aB * sqrt(max(NdotL * NdotV, 1.0e-4)));
        color += specularColor * lightColor * (ward * NdotL);
    }
    fragColor = vec4(color, 1.0);
}
