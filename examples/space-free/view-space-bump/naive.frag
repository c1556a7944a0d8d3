#version 450
// View-space bump mapping, fragment stage, written by hand (the space-free paper, Table 2, last
// row): the normal map's tangent-space normal is taken to eye space per pixel with the
// interpolated frame (a 3x3 matrix-vector product the tangent-space shader does not need),
// renormalized, and lit there with the same Lambert plus Blinn-Phong as the expert's.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    vec3 diffuseColor;
    vec3 lightColor;
    vec3 specularColor;
    float shininess;
};

layout(set = 0, binding = 2) uniform sampler2D normalMap;

layout(location = 0) in vec2 texCoo;
layout(location = 1) in vec3 T;
layout(location = 2) in vec3 B;
layout(location = 3) in vec3 N;
layout(location = 4) in vec3 L;
layout(location = 5) in vec3 V;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 n_t = texture(normalMap, texCoo).xyz * 2.0 - 1.0;
    vec3 n = normalize(mat3(T, B, N) * n_t);
    vec3 l = normalize(L);
    vec3 h = normalize(l + normalize(V));
    float nDotL = dot(n, l);
    vec3 diffuse = diffuseColor * lightColor * max(nDotL, 0.0);
    float highlight = pow(max(dot(n, h), 0.0), shininess);
    vec3 specular = nDotL > 0.0 ? specularColor * lightColor * highlight : vec3(0.0);
    fragColor = vec4(diffuse + specular, 1.0);
}
