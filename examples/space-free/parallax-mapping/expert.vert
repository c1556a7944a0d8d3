#version 450
// Parallax mapping, vertex stage, written by hand the way an experienced programmer would (the
// space-free paper's Table 2), in tangent space: the height field is marched in texture space,
// which is tangent space, and the tangent frames are orthonormal and the model rigid, so angles
// measured there are the viewer's and the lighting may stay there too. The light and eye
// positions are taken to object space once; the light and view vectors are differences of points
// in object space, taken to tangent space per vertex by three dot products with the mesh's frame
// (its transpose is its inverse) and passed on not normalized. The fragment stage needs no frame.
layout(std140, set = 0, binding = 0) uniform VertexUniforms {
    mat4 matO2W;
    mat4 matW2E;
    mat4 matE2C;
    mat4 matW2O;
    vec3 lightPos_w;
    vec3 eyePos_w;
};

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;  // handedness in w
layout(location = 3) in vec2 aTexCoord;

layout(location = 0) out vec2 texCoo;
layout(location = 1) out vec3 L;  // tangent space, surface to light
layout(location = 2) out vec3 V;  // tangent space, surface to eye

void main() {
    vec3 lightPos_o = (matW2O * vec4(lightPos_w, 1.0)).xyz;
    vec3 eyePos_o = (matW2O * vec4(eyePos_w, 1.0)).xyz;
    // The tangent frame (T, B, N), object space; B flipped where the texture is mirrored.
    vec3 T = aTangent.xyz;
    vec3 N = aNormal;
    vec3 B = cross(N, T) * aTangent.w;
    vec3 l = lightPos_o - aPosition;
    vec3 v = eyePos_o - aPosition;
    L = vec3(dot(l, T), dot(l, B), dot(l, N));
    V = vec3(dot(v, T), dot(v, B), dot(v, N));
    texCoo = aTexCoord;
    gl_Position = matE2C * (matW2E * (matO2W * vec4(aPosition, 1.0)));
}
