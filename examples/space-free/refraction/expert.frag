#version 450
// Refraction, fragment stage, written by hand (the space-free paper, Table 2), in world space:
// renormalize the interpolated normal and incoming direction, bend the ray by Snell's law (past the
// critical angle, reflect it), and look the environment up in the direction found.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    float etaRatio;
};

layout(set = 0, binding = 2) uniform samplerCube evtCubeMap;

layout(location = 0) in vec3 N;
layout(location = 1) in vec3 I;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 n = normalize(N);
    vec3 i = normalize(I);
    float cosI = -dot(i, n);
    float cosT2 = 1.0 - etaRatio * etaRatio * (1.0 - cosI * cosI);
    vec3 t = cosT2 > 0.0 ? etaRatio * i + (etaRatio * cosI - sqrt(cosT2)) * n : reflect(i, n);
    fragColor = texture(evtCubeMap, t);
}
