#version 450
// Two lights, written by hand: Lambertian diffuse of a key and a fill point light. Same interface
// as `weaver weave two-lights.tree --profile vulkan`, so one scene drives both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    vec3 lightColor;
    vec3 fillPos;
    vec3 fillColor;
};

layout(location = 0) in vec3 nor;
layout(location = 1) in vec3 vPosition_w;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    vec3 key = normalize(lightPos_w - vPosition_w);
    vec3 fill = normalize(fillPos - vPosition_w);
    vec3 lit = lightColor * (diffuseColor * max(dot(N, key), 0.0))
             + fillColor * (diffuseColor * max(dot(N, fill), 0.0));
    fragColor = vec4(lit, 1.0);
}
