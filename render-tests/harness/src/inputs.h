/* Input files: mesh, textures, uniform blobs and SPIR-V modules, plus the
 * SPIR-V scanner that tells us which bindings and attributes a shader uses. */
#ifndef WEAVER_INPUTS_H
#define WEAVER_INPUTS_H

#include <stddef.h>
#include <stdint.h>

#include "harness_interface.h" /* VERTEX_FLOATS, VERTEX_STRIDE, VERTEX_ATTRIBUTES, file headers */

struct App;

#define MAX_TEXTURES 16
#define MAX_BINDINGS 32

typedef struct {
    uint32_t binding;
    int cube;
    const char *path;
} TextureArg;

typedef struct {
    uint32_t vertex_count, index_count;
    float *vertices;   /* vertex_count * VERTEX_FLOATS */
    uint32_t *indices; /* index_count */
} Mesh;

typedef struct {
    uint32_t binding;
    int cube;
    const char *path;
    uint32_t width, height, layers;
    float *texels; /* width*height*layers*4, layer-major, rows top to bottom */
} Texture;

typedef struct {
    const char *path;
    uint8_t *data;
    size_t size;
} Blob;

typedef enum { DESC_UNIFORM, DESC_SAMPLER_2D, DESC_SAMPLER_CUBE } DescKind;

typedef struct {
    uint32_t binding;
    DescKind kind;
    uint32_t block_size; /* bytes the shader can read; uniforms only */
} ShaderBinding;

typedef enum { STAGE_VERTEX = 0, STAGE_FRAGMENT = 4 } ShaderStage; /* SPIR-V ExecutionModel */

typedef struct {
    const char *path;
    uint32_t *words;
    size_t word_count;
    char entry[64];
    ShaderBinding bindings[MAX_BINDINGS];
    uint32_t binding_count;
    uint32_t input_locations; /* bit i: an Input variable at Location i (non-builtin) */
} Shader;

typedef enum { SRC_VS_UNIFORMS, SRC_FS_UNIFORMS, SRC_TEXTURE, SRC_SHADOW } BindingSource;

/* One descriptor of the main pass, after matching shaders against inputs. */
typedef struct {
    uint32_t binding;
    DescKind kind;
    int in_vertex, in_fragment;
    BindingSource source;
    uint32_t texture; /* index into Inputs.textures for SRC_TEXTURE */
} ResolvedBinding;

typedef struct {
    Mesh mesh;
    Shader vert, frag, shadow_vert;
    int have_shadow;
    Blob vs_uniforms, fs_uniforms, shadow_uniforms;
    Texture textures[MAX_TEXTURES];
    uint32_t texture_count;
    ResolvedBinding bindings[MAX_BINDINGS];
    uint32_t binding_count;
} Inputs;

/* Scans a SPIR-V module for its entry point of the wanted execution model,
 * descriptor bindings (set 0 only) and input locations. Returns 0 on success,
 * otherwise writes a reason to err. Never reads out of bounds. */
int spirv_scan(Shader *sh, ShaderStage stage, char *err, size_t err_len);

const char *desc_kind_name(DescKind k);

/* Loads every input named by app->opt and cross-checks shader bindings
 * against the files supplied; fails with EXIT_INPUT on any mismatch. */
void inputs_load(struct App *app);
void inputs_free(Inputs *in);

#endif
