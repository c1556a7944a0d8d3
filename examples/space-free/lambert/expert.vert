#version 450
// Lambert, vertex stage, written by hand the way an experienced programmer would (the
// space-free paper's Listing 1, moved to object space): the model is rigid, so angles measured
// in object space are the viewer's. The light position is taken to object space once, and the
// normal and the light vector are passed on as they are, in object space: no normal matrix, no
// per-vertex transform of the normal.
layout(std140, set = 0, binding = 0) uniform VertexUniforms {
    mat4 matO2W;
    mat4 matW2E;
    mat4 matE2C;
    mat4 matW2O;
    vec3 lightPos_w;
};

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

layout(location = 0) out vec3 N;  // object space
layout(location = 1) out vec3 L;  // object space, surface to light, not normalized

void main() {
    vec3 lightPos_o = (matW2O * vec4(lightPos_w, 1.0)).xyz;
    N = aNormal;
    L = lightPos_o - aPosition;
    gl_Position = matE2C * (matW2E * (matO2W * vec4(aPosition, 1.0)));
}
