#version 450
// Bump mapping, fragment stage, written by hand (the space-free paper, Listing 3), in tangent
// space: the normal map's normal is used where it is stored, renormalized with the interpolated
// light and view vectors, then Lambert plus a Blinn-Phong highlight, zero where the light is
// behind the (bumped) surface.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    vec3 diffuseColor;
    vec3 lightColor;
    vec3 specularColor;
    float shininess;
};

layout(set = 0, binding = 2) uniform sampler2D normalMap;

layout(location = 0) in vec2 texCoo;
layout(location = 1) in vec3 L;
layout(location = 2) in vec3 V;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 n = normalize(texture(normalMap, texCoo).xyz * 2.0 - 1.0);
    vec3 l = normalize(L);
    vec3 h = normalize(l + normalize(V));
    float nDotL = dot(n, l);
    vec3 diffuse = diffuseColor * lightColor * max(nDotL, 0.0);
    float highlight = pow(max(dot(n, h), 0.0), shininess);
    vec3 specular = nDotL > 0.0 ? specularColor * lightColor * highlight : vec3(0.0);
    fragColor = vec4(diffuse + specular, 1.0);
}
