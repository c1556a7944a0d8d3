#version 450
// Bumpy glass, written by hand (AST paper, Figures 1 and 4; section 7.1 compares the weaver's
// output with such a shader): parallax-mapped normal map, Fresnel-weighted reflection and
// refraction of an environment map. Same interface as
// `weaver weave bumpy-glass.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    float bumpBias;
    float bumpScale;
    mat4 matNorO2W;
    float fresBias;
    float fresScale;
    float fresPower;
    float etaRatio;
};

layout(set = 0, binding = 2) uniform sampler2D heightTex;
layout(set = 0, binding = 3) uniform sampler2D normalMap;
layout(set = 0, binding = 4) uniform samplerCube evtCubeMap;

layout(location = 0) in vec3 vIncoming_w;
layout(location = 1) in vec3 vVew_t;
layout(location = 2) in vec2 texCoo;
layout(location = 3) in vec3 tan;
layout(location = 4) in vec3 bin;
layout(location = 5) in vec3 nor;

layout(location = 0) out vec4 fragColor;

void main() {
    float height = (texture(heightTex, texCoo).a + bumpBias) * bumpScale;
    vec2 uv = height * normalize(vVew_t).xy + texCoo;
    vec3 N_t = texture(normalMap, uv).xyz * 2.0 - 1.0;
    vec3 N = normalize((matNorO2W * vec4(mat3(tan, bin, nor) * N_t, 0.0)).xyz);
    vec3 I = normalize(vIncoming_w);
    float fresnel = fresBias + fresScale * pow(max(1.0 + dot(I, N), 1.0e-37), fresPower);
    fresnel = clamp(fresnel, 0.0, 1.0);
    // Refraction; past the critical angle, total internal reflection.
    float cosI = -dot(I, N);
    float cosT2 = 1.0 - etaRatio * etaRatio * (1.0 - cosI * cosI);
    vec3 T = cosT2 > 0.0 ? etaRatio * I + (etaRatio * cosI - sqrt(cosT2)) * N : reflect(I, N);
    fragColor = texture(evtCubeMap, reflect(I, N)) * fresnel
        + texture(evtCubeMap, T) * (1.0 - fresnel);
}
