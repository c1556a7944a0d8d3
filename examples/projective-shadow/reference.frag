#version 450
// Projective light, shadow map and Phong illumination, written by hand (AST paper, Figure 7).
// Same interface as `weaver weave projective-shadow.tree --profile vulkan`, so one scene drives
// both.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    mat4 matNorO2W;
    vec3 lightPos_w;
    vec3 diffuseColor;
    float shininess;
    vec3 specularColor;
    vec3 lightColor;
    float shadowBias;
    vec3 ambientColor;
};

layout(set = 0, binding = 2) uniform sampler2D projectorTex;
layout(set = 0, binding = 3) uniform sampler2D shadowMap;

layout(location = 0) in vec3 nor;
layout(location = 1) in vec3 vIncoming_w;
layout(location = 2) in vec3 vPosition_w;
layout(location = 3) in vec4 vLightTexCoo;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize((matNorO2W * vec4(nor, 0.0)).xyz);
    vec3 L = normalize(lightPos_w - vPosition_w);
    vec3 V = -normalize(vIncoming_w);
    float NdotL = dot(N, L);
    float highlight = pow(clamp(dot(reflect(-L, N), V), 0.0, 1.0), max(shininess, 1.0e-4));
    vec3 specular = NdotL > 0.0 ? specularColor * highlight : vec3(0.0);
    vec3 direct = lightColor * (diffuseColor * max(NdotL, 0.0) + specular);
    // Light space: xy/w on the slide and the shadow map, z/w the depth the map stores.
    vec3 p = vLightTexCoo.xyz / max(vLightTexCoo.w, 1.0e-6);
    vec3 slide = texture(projectorTex, p.xy).rgb;
    float occluder = texture(shadowMap, p.xy).r;
    bool inFrustum = vLightTexCoo.w > 0.0 && all(greaterThanEqual(p.xy, vec2(0.0)))
        && all(lessThanEqual(p.xy, vec2(1.0)));
    vec3 projected = inFrustum ? slide : vec3(0.0);
    float visibility = inFrustum ? step(p.z - shadowBias, occluder) : 1.0;
    fragColor = vec4(direct * projected * visibility + ambientColor * diffuseColor, 1.0);
}
