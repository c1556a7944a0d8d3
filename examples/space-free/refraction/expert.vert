#version 450
// Refraction, vertex stage, written by hand the way an experienced programmer would (the
// space-free paper's Table 2), in world space: the environment map is stored in world space, so
// refracting there leaves the lookup without a transform. The view is rigid, so angles measured
// in world space are the viewer's; the model is rigid too, so its own matrix takes the normal to
// world space (no inverse transpose). The incoming direction is a difference of points, formed per
// vertex from the world-space position the clip-space position needs anyway.
layout(std140, set = 0, binding = 0) uniform VertexUniforms {
    mat4 matO2W;
    mat4 matW2E;
    mat4 matE2C;
    vec3 eyePos_w;
};

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

layout(location = 0) out vec3 N;  // world space
layout(location = 1) out vec3 I;  // world space, eye to surface, not normalized

void main() {
    vec4 P = matO2W * vec4(aPosition, 1.0);
    N = mat3(matO2W) * aNormal;
    I = P.xyz - eyePos_w;
    gl_Position = matE2C * (matW2E * P);
}
