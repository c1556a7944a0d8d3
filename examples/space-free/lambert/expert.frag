#version 450
// Lambert, fragment stage, written by hand (the space-free paper, Listing 1), in object space:
// the interpolated normal and light vector are renormalized per pixel, the one metric
// operation left.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    vec3 diffuseColor;
    vec3 lightColor;
};

layout(location = 0) in vec3 N;
layout(location = 1) in vec3 L;

layout(location = 0) out vec4 fragColor;

void main() {
    float diffuse = max(dot(normalize(N), normalize(L)), 0.0);
    fragColor = vec4(diffuseColor * lightColor * diffuse, 1.0);
}
