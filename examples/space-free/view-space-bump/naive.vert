#version 450
// View-space bump mapping, vertex stage, written by hand: the space-free paper's deliberately
// inappropriate choice of space (Table 2, last row), kept to measure against. Everything is taken
// to eye space, as if the lighting were isotropic: the surface point and the light per vertex
// (matrix products), the tangent frame by the model-view matrix (tangent, bitangent) and its
// normal matrix (normal), and the light and view vectors are formed there. The fragment stage
// then has to take the normal map's normal from tangent to eye space, per pixel.
layout(std140, set = 0, binding = 0) uniform VertexUniforms {
    mat4 matO2W;
    mat4 matW2E;
    mat4 matE2C;
    mat4 matNorO2W;  // the inverse transpose of matO2W
    mat4 matNorW2E;  // the inverse transpose of matW2E
    vec3 lightPos_w;
};

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;  // handedness in w
layout(location = 3) in vec2 aTexCoord;

layout(location = 0) out vec2 texCoo;
layout(location = 1) out vec3 T;  // eye space: the tangent frame
layout(location = 2) out vec3 B;
layout(location = 3) out vec3 N;
layout(location = 4) out vec3 L;  // eye space, surface to light
layout(location = 5) out vec3 V;  // eye space, surface to eye

void main() {
    vec4 P_e = matW2E * (matO2W * vec4(aPosition, 1.0));
    mat3 dirO2E = mat3(matW2E) * mat3(matO2W);
    mat3 norO2E = mat3(matNorW2E) * mat3(matNorO2W);
    T = dirO2E * aTangent.xyz;
    B = dirO2E * (cross(aNormal, aTangent.xyz) * aTangent.w);
    N = norO2E * aNormal;
    vec3 lightPos_e = (matW2E * vec4(lightPos_w, 1.0)).xyz;
    L = lightPos_e - P_e.xyz;
    V = -P_e.xyz;  // the eye is at the origin of eye space
    texCoo = aTexCoord;
    gl_Position = matE2C * P_e;
}
