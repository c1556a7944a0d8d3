#version 450
// View-space bump mapping, written by hand: the space-free paper's deliberately badly placed
// shader (Table 2, last row). The same bump mapping and Blinn-Phong as bump-mapping/, but every
// vector is brought to view space per pixel: two matrix products, the tangent frame (three
// matrix-vector products), the surface point, the light and the view direction. The right space
// (tangent or world) needs none of that per pixel. Declares the bump-mapping shader's interface
// (woven with --profile vulkan) plus the view matrix and its normal matrix at the end of the
// block, so the same scene and vertex stage drive it.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    float shininess;
    vec3 specularColor;
    vec3 lightColor;
    mat4 matW2E;     // view matrix
    mat4 matNorW2E;  // its inverse transpose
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
    mat3 norO2E = mat3(matNorW2E) * mat3(matNorO2W);
    mat3 tangentToEye = mat3(norO2E * tan, norO2E * bin, norO2E * nor);
    vec3 N = normalize(tangentToEye * (texture(normalMap, texCoo).xyz * 2.0 - 1.0));
    vec3 P = (matW2E * vec4(vPosition_w, 1.0)).xyz;
    vec3 L = normalize((matW2E * vec4(lightPos_w, 1.0)).xyz - P);
    vec3 H = L - normalize(mat3(matW2E) * vIncoming_w);
    H = dot(H, H) > 1.0e-12 ? H * inversesqrt(dot(H, H)) : N;
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(N, H), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    fragColor = vec4(lightColor * (diffuseColor * max(NdotL, 0.0) + specular), 1.0);
}
