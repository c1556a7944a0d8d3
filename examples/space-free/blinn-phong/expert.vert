#version 450
// Blinn-Phong, vertex stage, written by hand the way an experienced programmer would (the
// space-free paper, Table 2), in object space: the model is rigid, so angles measured in object
// space are the viewer's. The light and eye positions are taken to object space once; the
// normal, the light vector and the view vector are passed on in object space, not normalized
// (a difference of points interpolates exactly; a normalized one would not).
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

layout(location = 0) out vec3 N;  // object space
layout(location = 1) out vec3 L;  // object space, surface to light
layout(location = 2) out vec3 V;  // object space, surface to eye

void main() {
    vec3 lightPos_o = (matW2O * vec4(lightPos_w, 1.0)).xyz;
    vec3 eyePos_o = (matW2O * vec4(eyePos_w, 1.0)).xyz;
    N = aNormal;
    L = lightPos_o - aPosition;
    V = eyePos_o - aPosition;
    gl_Position = matE2C * (matW2E * (matO2W * vec4(aPosition, 1.0)));
}
