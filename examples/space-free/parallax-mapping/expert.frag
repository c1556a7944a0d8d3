#version 450
// Parallax mapping, fragment stage, written by hand (the space-free paper, Table 2), in tangent
// space: the view ray is marched through the height field in 32 layers (every layer sampled, so
// derivatives stay defined; the coordinate interpolated between the last layer above and the
// first below), and the coordinate found addresses the normal map and the colour texture; the
// map's normal is used where it is stored, lit by Lambert plus a Blinn-Phong highlight, zero
// where the light is behind the (bumped) surface.
layout(std140, set = 0, binding = 1) uniform FragmentUniforms {
    float bumpScale;
    vec3 lightColor;
    float shininess;
    vec3 specularColor;
};

layout(set = 0, binding = 2) uniform sampler2D heightTex;
layout(set = 0, binding = 3) uniform sampler2D normalMap;
layout(set = 0, binding = 4) uniform sampler2D diffuseTex;

layout(location = 0) in vec2 texCoo;
layout(location = 1) in vec3 L;
layout(location = 2) in vec3 V;

layout(location = 0) out vec4 fragColor;

const int LAYERS = 32;

void main() {
    vec3 v = normalize(V);
    vec2 shift = v.xy / max(v.z, 0.1) * bumpScale / float(LAYERS);
    vec2 uv = texCoo, prevUv = texCoo;
    float prevGap = 0.0;
    bool hit = false;
    for (int i = 0; i <= LAYERS; i++) {
        vec2 at = texCoo - shift * float(i);
        float gap = 1.0 - texture(heightTex, at).a - float(i) / float(LAYERS);
        if (!hit && gap <= 0.0) {
            uv = mix(prevUv, at, i == 0 ? 1.0 : prevGap / (prevGap - gap));
            hit = true;
        }
        prevUv = at;
        prevGap = gap;
    }
    vec3 n = normalize(texture(normalMap, uv).xyz * 2.0 - 1.0);
    vec3 albedo = texture(diffuseTex, uv).rgb;
    vec3 l = normalize(L);
    vec3 h = normalize(l + v);
    float nDotL = dot(n, l);
    vec3 diffuse = albedo * lightColor * max(nDotL, 0.0);
    float highlight = pow(max(dot(n, h), 0.0), shininess);
    vec3 specular = nDotL > 0.0 ? specularColor * lightColor * highlight : vec3(0.0);
    fragColor = vec4(diffuse + specular, 1.0);
}
