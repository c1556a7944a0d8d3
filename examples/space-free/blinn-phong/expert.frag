#version 450
// Blinn-Phong, fragment stage, written by hand (the space-free paper, Table 2), in object
// space: renormalize the interpolated vectors, take the half vector, and light.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    vec3 diffuseColor;
    vec3 lightColor;
    vec3 specularColor;
    float shininess;
};

layout(location = 0) in vec3 N;
layout(location = 1) in vec3 L;
layout(location = 2) in vec3 V;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 n = normalize(N);
    vec3 l = normalize(L);
    vec3 h = normalize(l + normalize(V));
    float nDotL = dot(n, l);
    vec3 diffuse = diffuseColor * lightColor * max(nDotL, 0.0);
    float highlight = pow(max(dot(n, h), 0.0), shininess);
    vec3 specular = nDotL > 0.0 ? specularColor * lightColor * highlight : vec3(0.0);
    fragColor = vec4(diffuse + specular, 1.0);
}
