#include "app.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#if defined(__has_include)
#if __has_include(<spirv/unified1/spirv.h>)
#include <spirv/unified1/spirv.h>
#define WEAVER_HAVE_SPIRV_H 1
#endif
#endif

#ifndef WEAVER_HAVE_SPIRV_H
/* Only the handful of SPIR-V constants the scanner needs, values from the
 * SPIR-V 1.6 unified specification. */
enum {
    SpvMagicNumber = 0x07230203,
    SpvOpEntryPoint = 15,
    SpvOpTypeBool = 20,
    SpvOpTypeInt = 21,
    SpvOpTypeFloat = 22,
    SpvOpTypeVector = 23,
    SpvOpTypeMatrix = 24,
    SpvOpTypeImage = 25,
    SpvOpTypeSampler = 26,
    SpvOpTypeSampledImage = 27,
    SpvOpTypeArray = 28,
    SpvOpTypeRuntimeArray = 29,
    SpvOpTypeStruct = 30,
    SpvOpTypePointer = 32,
    SpvOpConstant = 43,
    SpvOpSpecConstant = 50,
    SpvOpVariable = 59,
    SpvOpFunction = 54,
    SpvOpFunctionEnd = 56,
    SpvOpDecorate = 71,
    SpvOpMemberDecorate = 72,
    SpvDecorationBlock = 2,
    SpvDecorationBufferBlock = 3,
    SpvDecorationRowMajor = 4,
    SpvDecorationArrayStride = 6,
    SpvDecorationMatrixStride = 7,
    SpvDecorationBuiltIn = 11,
    SpvDecorationLocation = 30,
    SpvDecorationBinding = 33,
    SpvDecorationDescriptorSet = 34,
    SpvDecorationOffset = 35,
    SpvStorageClassUniformConstant = 0,
    SpvStorageClassInput = 1,
    SpvStorageClassUniform = 2,
    SpvStorageClassPushConstant = 9,
    SpvStorageClassStorageBuffer = 12,
    SpvDim2D = 1,
    SpvDimCube = 3,
};
#endif

#ifdef WEAVER_HAVE_SPIRV_TOOLS
#include <spirv-tools/libspirv.h>
#endif

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "file formats are little endian and are read by memcpy; port the loaders first"
#endif

/* ---------------------------------------------------------------- files */

static void *read_whole_file(App *app, const char *path, const char *what, size_t *size_out)
{
    struct stat st;
    if (stat(path, &st) != 0)
        app_fail(app, EXIT_INPUT, "%s: cannot open %s: %s", path, what, strerror(errno));
    if (!S_ISREG(st.st_mode))
        app_fail(app, EXIT_INPUT, "%s: %s is not a regular file", path, what);
    FILE *f = fopen(path, "rb");
    if (!f)
        app_fail(app, EXIT_INPUT, "%s: cannot open %s: %s", path, what, strerror(errno));
    size_t size = (size_t)st.st_size;
    /* +1 so that an empty file still yields a valid pointer to free */
    uint8_t *data = malloc(size + 1);
    if (!data) {
        fclose(f);
        app_fail(app, EXIT_INPUT, "%s: %s too large (%zu bytes) to load", path, what, size);
    }
    size_t got = fread(data, 1, size, f);
    int read_error = ferror(f);
    fclose(f);
    if (got != size || read_error) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: read error on %s", path, what);
    }
    *size_out = size;
    return data;
}

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void load_mesh(App *app, const char *path, Mesh *mesh)
{
    size_t size;
    uint8_t *data = read_whole_file(app, path, "mesh", &size);
    if (size < MESH_HEADER_BYTES || memcmp(data, MESH_MAGIC, MESH_MAGIC_BYTES) != 0) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: not a mesh file (%s)", path,
                 size < MESH_MAGIC_BYTES ? "shorter than the magic" : "wrong magic, expected " MESH_MAGIC_TEXT);
    }
    uint32_t vc = le32(data + MESH_VERTEX_COUNT_OFFSET), ic = le32(data + MESH_INDEX_COUNT_OFFSET);
    uint64_t expected = MESH_HEADER_BYTES + (uint64_t)vc * VERTEX_STRIDE + (uint64_t)ic * INDEX_BYTES;
    const char *problem = NULL;
    if (vc == 0 || ic == 0)
        problem = "mesh has no vertices or no indices";
    else if (ic % 3 != 0)
        problem = "index count is not a multiple of 3 (triangle list)";
    else if (size < expected)
        problem = "truncated";
    else if (size > expected)
        problem = "trailing bytes after the indices";
    if (problem) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: %s (header: %u vertices, %u indices = %llu bytes; file has %zu)",
                 path, problem, vc, ic, (unsigned long long)expected, size);
    }
    mesh->vertex_count = vc;
    mesh->index_count = ic;
    mesh->vertices = malloc((size_t)vc * VERTEX_STRIDE);
    mesh->indices = malloc((size_t)ic * INDEX_BYTES);
    if (!mesh->vertices || !mesh->indices) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: mesh too large to load", path);
    }
    memcpy(mesh->vertices, data + MESH_HEADER_BYTES, (size_t)vc * VERTEX_STRIDE);
    memcpy(mesh->indices, data + MESH_HEADER_BYTES + (size_t)vc * VERTEX_STRIDE, (size_t)ic * INDEX_BYTES);
    free(data);
    /* An out-of-range index is undefined behaviour on the device; reject it here. */
    for (uint32_t i = 0; i < ic; i++)
        if (mesh->indices[i] >= vc)
            app_fail(app, EXIT_INPUT, "%s: index %u is %u but there are only %u vertices", path, i,
                     mesh->indices[i], vc);
}

/* a * b, or UINT64_MAX if that does not fit. */
static uint64_t mul_saturated(uint64_t a, uint64_t b)
{
    return b != 0 && a > UINT64_MAX / b ? UINT64_MAX : a * b;
}

static uint64_t add_saturated(uint64_t a, uint64_t b)
{
    return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

static void load_texture(App *app, const TextureArg *arg, Texture *tex)
{
    size_t size;
    uint8_t *data = read_whole_file(app, arg->path, "texture", &size);
    if (size < TEXTURE_HEADER_BYTES || memcmp(data, TEXTURE_MAGIC, TEXTURE_MAGIC_BYTES) != 0) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: not a texture file (%s)", arg->path,
                 size < TEXTURE_MAGIC_BYTES ? "shorter than the magic" : "wrong magic, expected " TEXTURE_MAGIC_TEXT);
    }
    uint32_t w = le32(data + TEXTURE_WIDTH_OFFSET), h = le32(data + TEXTURE_HEIGHT_OFFSET),
             layers = le32(data + TEXTURE_LAYERS_OFFSET);
    /* Saturating: 2^31 x 2^31 texels of 16 bytes would otherwise wrap
     * around to 0 and match a header-only file. No file is UINT64_MAX long. */
    uint64_t expected = add_saturated(TEXTURE_HEADER_BYTES,
                                      mul_saturated(mul_saturated((uint64_t)w * h, layers), TEXEL_BYTES));
    uint32_t want_layers = arg->cube ? TEXTURE_LAYERS_CUBE : TEXTURE_LAYERS_2D;
    char problem[160] = "";
    if (w == 0 || h == 0)
        snprintf(problem, sizeof problem, "zero width or height");
    else if (layers != want_layers)
        snprintf(problem, sizeof problem, "%s texture needs %u layer(s), file has %u",
                 arg->cube ? "cube" : "2d", want_layers, layers);
    else if (arg->cube && w != h)
        snprintf(problem, sizeof problem, "cube faces must be square, file has %ux%u", w, h);
    else if (expected == UINT64_MAX)
        snprintf(problem, sizeof problem, "size mismatch: header %ux%ux%u needs more than 2^64 bytes, file has %zu",
                 w, h, layers, size);
    else if (size != expected)
        snprintf(problem, sizeof problem, "size mismatch: header %ux%ux%u needs %llu bytes, file has %zu",
                 w, h, layers, (unsigned long long)expected, size);
    if (problem[0]) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: %s", arg->path, problem);
    }
    tex->binding = arg->binding;
    tex->cube = arg->cube;
    tex->path = arg->path;
    tex->width = w;
    tex->height = h;
    tex->layers = layers;
    tex->texels = malloc(size - TEXTURE_HEADER_BYTES);
    if (!tex->texels) {
        free(data);
        app_fail(app, EXIT_INPUT, "%s: texture too large to load", arg->path);
    }
    memcpy(tex->texels, data + TEXTURE_HEADER_BYTES, size - TEXTURE_HEADER_BYTES);
    free(data);
}

static void load_blob(App *app, const char *path, Blob *blob)
{
    blob->path = path;
    blob->data = read_whole_file(app, path, "uniform file", &blob->size);
    if (blob->size == 0)
        app_fail(app, EXIT_INPUT, "%s: uniform file is empty", path);
}

#ifdef WEAVER_HAVE_SPIRV_TOOLS
/* Copies the first line of src, writing each byte outside printable ASCII
 * as \xNN: spirv-val quotes names from the module, and a hostile module's
 * bytes must not break the one-line message or reach the terminal raw. */
static void first_line_printable(char *dst, size_t dst_len, const char *src)
{
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)src; *p && *p != '\n'; p++) {
        int printable = *p >= 0x20 && *p < 0x7f;
        size_t len = printable ? 1 : 4;
        if (n + len >= dst_len)
            break;
        if (printable)
            dst[n] = (char)*p;
        else
            snprintf(dst + n, 5, "\\x%02x", *p);
        n += len;
    }
    dst[n] = 0;
}
#endif

static void load_shader(App *app, const char *path, ShaderStage stage, Shader *sh)
{
    size_t size;
    sh->path = path;
    sh->words = read_whole_file(app, path, "SPIR-V module", &size);
    if (size % 4 != 0)
        app_fail(app, EXIT_INPUT, "%s: bad SPIR-V: size %zu is not a multiple of 4", path, size);
    sh->word_count = size / 4;
    char err[200];
    if (spirv_scan(sh, stage, err, sizeof err) != 0)
        app_fail(app, EXIT_INPUT, "%s: bad SPIR-V: %s", path, err);
#ifdef WEAVER_HAVE_SPIRV_TOOLS
    /* Vulkan 1.1 consumes SPIR-V up to 1.3. */
    spv_context ctx = spvContextCreate(SPV_ENV_VULKAN_1_1);
    spv_diagnostic diag = NULL;
    spv_result_t r = ctx ? spvValidateBinary(ctx, sh->words, sh->word_count, &diag) : SPV_ERROR_INTERNAL;
    if (r != SPV_SUCCESS)
        first_line_printable(err, sizeof err, diag && diag->error ? diag->error : "rejected by spirv-val");
    spvDiagnosticDestroy(diag);
    spvContextDestroy(ctx);
    if (r != SPV_SUCCESS)
        app_fail(app, EXIT_INPUT, "%s: bad SPIR-V: %s", path, err);
#endif
    if (stage == STAGE_VERTEX && (sh->input_locations >> VERTEX_ATTRIBUTES) != 0) {
        int loc = 0;
        while (!((sh->input_locations >> loc) & 1) || loc < VERTEX_ATTRIBUTES)
            loc++;
        app_fail(app, EXIT_INPUT, "%s: vertex input at location %d, but the mesh only supplies locations 0-%d",
                 path, loc, VERTEX_ATTRIBUTES - 1);
    }
}

/* ---------------------------------------------------------- SPIR-V scan */

typedef struct {
    uint32_t def; /* word offset of the instruction defining this id; 0 = none */
    int32_t binding, set, location;
    uint32_t array_stride;
    uint8_t builtin, block, buffer_block;
} IdInfo;

/* Pass 1 appends one of these per OpMemberDecorate it keeps (order: its
 * position); merge_member_decorations then sorts them and folds each
 * struct member's decorations into one, for lookups by binary search.
 * Appending and sorting keeps a module with millions of member
 * decorations linear-logarithmic instead of quadratic. */
typedef struct {
    uint32_t type, member, offset, matrix_stride;
    uint8_t has_offset, has_matrix_stride, row_major;
    size_t order;
} MemberInfo;

typedef struct {
    const uint32_t *w;
    uint32_t bound;
    IdInfo *ids;
    MemberInfo *members;
    size_t member_count, member_cap;
    uint32_t steps; /* bounds the work a hostile module can cause */
    char *err;
    size_t err_len;
} Scan;

static int scan_error(Scan *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int scan_error(Scan *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->err, s->err_len, fmt, ap);
    va_end(ap);
    return -1;
}

/* Returns the defining instruction of id, or NULL if id is out of range or
 * undefined; *op and *wc receive its opcode and word count. */
static const uint32_t *def_of(const Scan *s, uint32_t id, uint32_t *op, uint32_t *wc)
{
    if (id == 0 || id >= s->bound || s->ids[id].def == 0)
        return NULL;
    const uint32_t *p = s->w + s->ids[id].def;
    *op = p[0] & 0xffff;
    *wc = p[0] >> 16;
    return p;
}

static MemberInfo *append_member_decoration(Scan *s, uint32_t type, uint32_t member)
{
    if (s->member_count == s->member_cap) {
        size_t cap = s->member_cap ? s->member_cap * 2 : 64;
        MemberInfo *m = realloc(s->members, cap * sizeof *m);
        if (!m)
            return NULL;
        s->members = m;
        s->member_cap = cap;
    }
    MemberInfo *m = &s->members[s->member_count];
    memset(m, 0, sizeof *m);
    m->type = type;
    m->member = member;
    m->order = s->member_count++;
    return m;
}

static int compare_member_key(const void *a, const void *b)
{
    const MemberInfo *x = a, *y = b;
    if (x->type != y->type)
        return x->type < y->type ? -1 : 1;
    if (x->member != y->member)
        return x->member < y->member ? -1 : 1;
    return 0;
}

static int compare_member_order(const void *a, const void *b)
{
    int key = compare_member_key(a, b);
    if (key)
        return key;
    const MemberInfo *x = a, *y = b;
    return (x->order > y->order) - (x->order < y->order);
}

/* Sorts by (struct, member, position) and folds each member's decorations
 * into its first record, later ones overriding earlier ones. */
static void merge_member_decorations(Scan *s)
{
    if (s->member_count == 0)
        return;
    qsort(s->members, s->member_count, sizeof *s->members, compare_member_order);
    size_t kept = 0;
    for (size_t i = 0; i < s->member_count; i++) {
        const MemberInfo *m = &s->members[i];
        if (kept == 0 || compare_member_key(&s->members[kept - 1], m) != 0) {
            s->members[kept++] = *m;
            continue;
        }
        MemberInfo *into = &s->members[kept - 1];
        if (m->has_offset) {
            into->offset = m->offset;
            into->has_offset = 1;
        }
        if (m->has_matrix_stride) {
            into->matrix_stride = m->matrix_stride;
            into->has_matrix_stride = 1;
        }
        into->row_major |= m->row_major;
    }
    s->member_count = kept;
}

/* After merge_member_decorations: the member's decorations, or NULL. */
static const MemberInfo *member_info(const Scan *s, uint32_t type, uint32_t member)
{
    if (s->member_count == 0)
        return NULL;
    MemberInfo key = {.type = type, .member = member};
    return bsearch(&key, s->members, s->member_count, sizeof *s->members, compare_member_key);
}

static int constant_u32(Scan *s, uint32_t id, uint32_t *value)
{
    uint32_t op, wc;
    const uint32_t *p = def_of(s, id, &op, &wc);
    if (!p || (op != SpvOpConstant && op != SpvOpSpecConstant) || wc < 4)
        return scan_error(s, "array length %%%u is not a constant", id);
    *value = p[3];
    return 0;
}

static int type_extent(Scan *s, uint32_t id, uint32_t matrix_stride, int row_major, int depth,
                       uint64_t *out);

static int scalar_extent(Scan *s, uint32_t id, const uint32_t *p, uint32_t wc, uint64_t *out)
{
    if (wc < 3 || p[2] == 0 || p[2] % 8 != 0 || p[2] > 64)
        return scan_error(s, "bad scalar type %%%u", id);
    *out = p[2] / 8;
    return 0;
}

static int vector_extent(Scan *s, uint32_t id, const uint32_t *p, uint32_t wc, int depth, uint64_t *out)
{
    uint64_t comp;
    if (wc < 4 || p[3] < 2 || p[3] > 4)
        return scan_error(s, "bad vector type %%%u", id);
    if (type_extent(s, p[2], 0, 0, depth + 1, &comp))
        return -1;
    *out = mul_saturated(comp, p[3]);
    return 0;
}

static int matrix_extent(Scan *s, uint32_t id, const uint32_t *p, uint32_t wc, uint32_t matrix_stride,
                         int row_major, int depth, uint64_t *out)
{
    uint32_t cop, cwc;
    const uint32_t *col = wc >= 4 ? def_of(s, p[2], &cop, &cwc) : NULL;
    if (!col || cop != SpvOpTypeVector || cwc < 4 || p[3] < 2 || p[3] > 4)
        return scan_error(s, "bad matrix type %%%u", id);
    if (matrix_stride == 0)
        return scan_error(s, "matrix in uniform block without MatrixStride");
    uint64_t comp;
    if (type_extent(s, col[2], 0, 0, depth + 1, &comp))
        return -1;
    uint32_t cols = p[3], rows = col[3];
    if (row_major)
        *out = add_saturated((uint64_t)(rows - 1) * matrix_stride, mul_saturated(cols, comp));
    else
        *out = add_saturated((uint64_t)(cols - 1) * matrix_stride, mul_saturated(rows, comp));
    return 0;
}

static int array_extent(Scan *s, uint32_t id, const uint32_t *p, uint32_t wc, uint32_t matrix_stride,
                        int row_major, int depth, uint64_t *out)
{
    uint32_t len;
    uint64_t elem;
    if (wc < 4)
        return scan_error(s, "bad array type %%%u", id);
    if (constant_u32(s, p[3], &len))
        return -1;
    uint32_t stride = s->ids[id].array_stride;
    if (len == 0 || stride == 0)
        return scan_error(s, "array %%%u without length or ArrayStride", id);
    if (type_extent(s, p[2], matrix_stride, row_major, depth + 1, &elem))
        return -1;
    *out = add_saturated((uint64_t)(len - 1) * stride, elem);
    return 0;
}

static int struct_extent(Scan *s, uint32_t id, const uint32_t *p, uint32_t wc, int depth, uint64_t *out)
{
    uint64_t extent = 0;
    for (uint32_t m = 0; m + 2 < wc; m++) {
        const MemberInfo *mi = member_info(s, id, m);
        if (!mi || !mi->has_offset)
            return scan_error(s, "struct %%%u member %u has no Offset", id, m);
        uint64_t sz;
        if (type_extent(s, p[2 + m], mi->matrix_stride, mi->row_major, depth + 1, &sz))
            return -1;
        if (add_saturated(mi->offset, sz) > extent)
            extent = add_saturated(mi->offset, sz);
    }
    *out = extent;
    return 0;
}

/* The number of bytes a shader can read from a value of this type, i.e.
 * from its first byte to its last, with std140/std430 strides taken from the
 * module's own decorations rather than re-derived. Sums and products
 * saturate at UINT64_MAX: nested arrays with huge lengths and strides must
 * not wrap around to a small size that a short uniform file satisfies. */
static int type_extent(Scan *s, uint32_t id, uint32_t matrix_stride, int row_major, int depth,
                       uint64_t *out)
{
    uint32_t op, wc;
    const uint32_t *p = def_of(s, id, &op, &wc);
    if (!p)
        return scan_error(s, "reference to undefined type %%%u", id);
    if (depth > 32 || ++s->steps > 1000000)
        return scan_error(s, "types nested too deeply or too large");
    switch (op) {
    case SpvOpTypeInt:
    case SpvOpTypeFloat:
        return scalar_extent(s, id, p, wc, out);
    case SpvOpTypeVector:
        return vector_extent(s, id, p, wc, depth, out);
    case SpvOpTypeMatrix:
        return matrix_extent(s, id, p, wc, matrix_stride, row_major, depth, out);
    case SpvOpTypeArray:
        return array_extent(s, id, p, wc, matrix_stride, row_major, depth, out);
    case SpvOpTypeStruct:
        return struct_extent(s, id, p, wc, depth, out);
    default:
        return scan_error(s, "unsupported type (opcode %u) in uniform block", op);
    }
}

/* Shader locations one Input variable of this type occupies. */
static uint32_t location_count(Scan *s, uint32_t id, int depth)
{
    uint32_t op, wc, len;
    const uint32_t *p = def_of(s, id, &op, &wc);
    if (!p || depth > 8 || ++s->steps > 1000000)
        return 1;
    if (op == SpvOpTypeMatrix && wc >= 4)
        return p[3];
    if (op == SpvOpTypeArray && wc >= 4 && constant_u32(s, p[3], &len) == 0)
        return len * location_count(s, p[2], depth + 1);
    return 1;
}

static int scan_input_variable(Scan *s, Shader *sh, ShaderStage stage, uint32_t id, uint32_t pointee)
{
    IdInfo *v = &s->ids[id];
    if (stage != STAGE_VERTEX || v->builtin)
        return 0;
    if (v->location < 0) {
        uint32_t top, twc;
        const uint32_t *t = def_of(s, pointee, &top, &twc);
        if (t && top == SpvOpTypeStruct)
            return 0; /* builtin-only input block */
        return scan_error(s, "vertex input %%%u has no Location", id);
    }
    uint32_t n = location_count(s, pointee, 0);
    for (uint32_t i = 0; i < n; i++) {
        uint32_t loc = (uint32_t)v->location + i;
        if (loc >= 32)
            return scan_error(s, "vertex input location %u out of range", loc);
        sh->input_locations |= 1u << loc;
    }
    return 0;
}

static int scan_uniform_block(Scan *s, uint32_t pointee, ShaderBinding *b)
{
    uint64_t extent;
    if (type_extent(s, pointee, 0, 0, 0, &extent))
        return -1;
    if (extent == 0 || extent > (1u << 30))
        return scan_error(s, "uniform block at binding %u has implausible size %llu", b->binding,
                          (unsigned long long)extent);
    b->kind = DESC_UNIFORM;
    b->block_size = (uint32_t)extent;
    return 0;
}

/* t: the OpTypeSampledImage a UniformConstant variable points to. */
static int scan_sampler(Scan *s, const uint32_t *t, ShaderBinding *b)
{
    uint32_t iop, iwc;
    const uint32_t *img = def_of(s, t[2], &iop, &iwc);
    if (!img || iop != SpvOpTypeImage || iwc < 9)
        return scan_error(s, "sampler at binding %u has no image type", b->binding);
    uint32_t sop, swc;
    const uint32_t *sampled = def_of(s, img[2], &sop, &swc);
    if (!sampled || sop != SpvOpTypeFloat)
        return scan_error(s, "sampler at binding %u is not a float sampler", b->binding);
    if (img[5] != 0 || img[6] != 0)
        return scan_error(s, "sampler at binding %u is arrayed or multisampled; not supported", b->binding);
    if (img[3] == SpvDim2D)
        b->kind = DESC_SAMPLER_2D;
    else if (img[3] == SpvDimCube)
        b->kind = DESC_SAMPLER_CUBE;
    else
        return scan_error(s, "sampler at binding %u has dimensionality %u; only 2D and Cube are supported",
                          b->binding, img[3]);
    return 0;
}

static int add_binding(Scan *s, Shader *sh, ShaderBinding b)
{
    for (uint32_t i = 0; i < sh->binding_count; i++)
        if (sh->bindings[i].binding == b.binding)
            return scan_error(s, "binding %u declared twice", b.binding);
    if (sh->binding_count == MAX_BINDINGS)
        return scan_error(s, "more than %d bindings", MAX_BINDINGS);
    sh->bindings[sh->binding_count++] = b;
    return 0;
}

/* A Uniform, UniformConstant or StorageBuffer variable: a descriptor. */
static int scan_resource(Scan *s, Shader *sh, uint32_t id, uint32_t sc, uint32_t pointee)
{
    const IdInfo *v = &s->ids[id];
    if (v->binding < 0 || v->set < 0)
        return scan_error(s, "resource %%%u lacks a DescriptorSet/Binding decoration", id);
    if (v->set != DESCRIPTOR_SET)
        return scan_error(s, "binding %d is in descriptor set %d; only set %d is supported", v->binding,
                          v->set, DESCRIPTOR_SET);

    uint32_t top, twc;
    const uint32_t *t = def_of(s, pointee, &top, &twc);
    if (!t)
        return scan_error(s, "resource %%%u has an undefined type", id);
    if (top == SpvOpTypeArray || top == SpvOpTypeRuntimeArray)
        return scan_error(s, "binding %d is an array of descriptors; not supported", v->binding);

    ShaderBinding b = {.binding = (uint32_t)v->binding};
    int r;
    if (sc == SpvStorageClassUniform && top == SpvOpTypeStruct && s->ids[pointee].block)
        r = scan_uniform_block(s, pointee, &b);
    else if (sc == SpvStorageClassUniformConstant && top == SpvOpTypeSampledImage && twc >= 3)
        r = scan_sampler(s, t, &b);
    else
        r = scan_error(s, "binding %d is not a uniform block or combined image sampler; not supported",
                       v->binding);
    return r ? r : add_binding(s, sh, b);
}

static int scan_variable(Scan *s, Shader *sh, ShaderStage stage, const uint32_t *p)
{
    uint32_t ptr = p[1], id = p[2], sc = p[3];
    uint32_t op, wc;
    const uint32_t *pt = def_of(s, ptr, &op, &wc);
    if (!pt || op != SpvOpTypePointer || wc < 4)
        return scan_error(s, "variable %%%u has no pointer type", id);
    uint32_t pointee = pt[3];

    if (sc == SpvStorageClassInput)
        return scan_input_variable(s, sh, stage, id, pointee);
    if (sc == SpvStorageClassPushConstant)
        return scan_error(s, "push constants are not supported (nothing supplies them)");
    if (sc != SpvStorageClassUniform && sc != SpvStorageClassUniformConstant &&
        sc != SpvStorageClassStorageBuffer)
        return 0;
    return scan_resource(s, sh, id, sc, pointee);
}

/* Function nesting seen by pass 1: the cheap tell of a truncated module. */
typedef struct {
    int in_function, functions;
    uint32_t last_op;
} FunctionTrack;

static int track_function(Scan *s, FunctionTrack *ft, uint32_t op, size_t i)
{
    ft->last_op = op;
    if (op == SpvOpFunction) {
        if (ft->in_function)
            return scan_error(s, "OpFunction inside a function at word %zu", i);
        ft->in_function = 1;
        ft->functions++;
    } else if (op == SpvOpFunctionEnd) {
        if (!ft->in_function)
            return scan_error(s, "OpFunctionEnd outside a function at word %zu", i);
        ft->in_function = 0;
    }
    return 0;
}

static int scan_entry_point(Scan *s, Shader *sh, ShaderStage stage, const uint32_t *p, uint32_t wc,
                            int *found_entry)
{
    if (wc < 4)
        return scan_error(s, "short OpEntryPoint");
    if (p[1] == (uint32_t)stage && !*found_entry) {
        size_t max = (size_t)(wc - 3) * 4;
        const char *name = (const char *)(p + 3);
        size_t len = strnlen(name, max);
        if (len == max || len >= sizeof sh->entry)
            return scan_error(s, "unterminated or overlong entry point name");
        memcpy(sh->entry, name, len + 1);
        *found_entry = 1;
    }
    return 0;
}

static int scan_decorate(Scan *s, const uint32_t *p, uint32_t wc)
{
    if (wc < 3 || p[1] >= s->bound)
        return scan_error(s, "bad OpDecorate");
    if ((p[2] == SpvDecorationBinding || p[2] == SpvDecorationDescriptorSet ||
         p[2] == SpvDecorationLocation || p[2] == SpvDecorationArrayStride) &&
        wc < 4)
        return scan_error(s, "short OpDecorate");
    IdInfo *info = &s->ids[p[1]];
    switch (p[2]) {
    case SpvDecorationBinding: info->binding = (int32_t)(p[3] & 0x7fffffff); break;
    case SpvDecorationDescriptorSet: info->set = (int32_t)(p[3] & 0x7fffffff); break;
    case SpvDecorationLocation: info->location = (int32_t)(p[3] & 0x7fffffff); break;
    case SpvDecorationArrayStride: info->array_stride = p[3]; break;
    case SpvDecorationBuiltIn: info->builtin = 1; break;
    case SpvDecorationBlock: info->block = 1; break;
    case SpvDecorationBufferBlock: info->buffer_block = 1; break;
    default: break;
    }
    return 0;
}

static int scan_member_decorate(Scan *s, const uint32_t *p, uint32_t wc)
{
    if (wc < 4 || p[1] >= s->bound)
        return scan_error(s, "bad OpMemberDecorate");
    if (p[3] != SpvDecorationOffset && p[3] != SpvDecorationMatrixStride && p[3] != SpvDecorationRowMajor)
        return 0;
    if (p[3] != SpvDecorationRowMajor && wc < 5)
        return scan_error(s, "short OpMemberDecorate");
    MemberInfo *m = append_member_decoration(s, p[1], p[2]);
    if (!m)
        return scan_error(s, "out of memory");
    if (p[3] == SpvDecorationOffset) {
        m->offset = p[4];
        m->has_offset = 1;
    } else if (p[3] == SpvDecorationMatrixStride) {
        m->matrix_stride = p[4];
        m->has_matrix_stride = 1;
    } else {
        m->row_major = 1;
    }
    return 0;
}

/* Remembers where the types, constants and variables that later lookups
 * need are defined; other instructions are skipped. */
static int record_definition(Scan *s, uint32_t op, const uint32_t *p, uint32_t wc, size_t i)
{
    switch (op) {
    case SpvOpTypeBool: case SpvOpTypeInt: case SpvOpTypeFloat: case SpvOpTypeVector:
    case SpvOpTypeMatrix: case SpvOpTypeImage: case SpvOpTypeSampler:
    case SpvOpTypeSampledImage: case SpvOpTypeArray: case SpvOpTypeRuntimeArray:
    case SpvOpTypeStruct: case SpvOpTypePointer:
        if (wc < 2 || p[1] == 0 || p[1] >= s->bound)
            return scan_error(s, "type id out of range at word %zu", i);
        s->ids[p[1]].def = (uint32_t)i;
        return 0;
    case SpvOpConstant: case SpvOpSpecConstant: case SpvOpVariable:
        if (wc < 3 || p[2] == 0 || p[2] >= s->bound || (op == SpvOpVariable && wc < 4))
            return scan_error(s, "result id out of range at word %zu", i);
        s->ids[p[2]].def = (uint32_t)i;
        return 0;
    default:
        return 0;
    }
}

static int scan_instruction(Scan *s, Shader *sh, ShaderStage stage, const uint32_t *p, size_t i,
                            int *found_entry)
{
    uint32_t wc = p[0] >> 16, op = p[0] & 0xffff;
    switch (op) {
    case SpvOpEntryPoint: return scan_entry_point(s, sh, stage, p, wc, found_entry);
    case SpvOpDecorate: return scan_decorate(s, p, wc);
    case SpvOpMemberDecorate: return scan_member_decorate(s, p, wc);
    default: return record_definition(s, op, p, wc, i);
    }
}

/* Pass 1: decorations and definitions, so pass 2 can resolve forward refs. */
static int scan_definitions(Scan *s, Shader *sh, ShaderStage stage)
{
    const uint32_t *w = sh->words;
    size_t n = sh->word_count;
    int found_entry = 0;
    FunctionTrack ft = {0};
    for (size_t i = 5; i < n;) {
        uint32_t wc = w[i] >> 16, op = w[i] & 0xffff;
        if (wc == 0 || wc > n - i)
            return scan_error(s, "instruction at word %zu overruns the module", i);
        if (track_function(s, &ft, op, i) || scan_instruction(s, sh, stage, w + i, i, &found_entry))
            return -1;
        i += wc;
    }
    /* A cut-off module usually still parses instruction by instruction;
     * an unterminated function is the cheap tell. */
    if (ft.functions == 0 || ft.in_function || ft.last_op != SpvOpFunctionEnd)
        return scan_error(s, "module is truncated or has no complete function");
    if (!found_entry)
        return scan_error(s, "no %s entry point (wrong stage?)",
                          stage == STAGE_VERTEX ? "vertex" : "fragment");
    return 0;
}

static int scan_module(Scan *s, Shader *sh, ShaderStage stage)
{
    if (scan_definitions(s, sh, stage))
        return -1;
    merge_member_decorations(s);
    /* Pass 2: global variables. Function-local ones have storage class
     * Function and are skipped by scan_variable. */
    const uint32_t *w = sh->words;
    for (size_t i = 5; i < sh->word_count; i += w[i] >> 16)
        if ((w[i] & 0xffff) == SpvOpVariable && scan_variable(s, sh, stage, w + i))
            return -1;
    return 0;
}

int spirv_scan(Shader *sh, ShaderStage stage, char *err, size_t err_len)
{
    Scan s = {.w = sh->words, .err = err, .err_len = err_len};
    sh->binding_count = 0;
    sh->input_locations = 0;
    sh->entry[0] = 0;
    if (sh->word_count < 5)
        return scan_error(&s, "too short for a SPIR-V header");
    if (sh->words[0] != SpvMagicNumber)
        return scan_error(&s, "wrong magic 0x%08x, expected 0x%08x", sh->words[0], (unsigned)SpvMagicNumber);
    uint32_t version = sh->words[1];
    /* Vulkan 1.1 accepts SPIR-V 1.0 to 1.3. */
    if ((version & 0xff0000ffu) != 0 || version < 0x00010000u || version > 0x00010300u)
        return scan_error(&s, "unsupported SPIR-V version word 0x%08x (Vulkan 1.1 takes 1.0-1.3)", version);
    /* Reserved and required to be 0; drivers reject anything else. */
    if (sh->words[4] != 0)
        return scan_error(&s, "reserved schema word is 0x%08x, not 0", sh->words[4]);
    s.bound = sh->words[3];
    if (s.bound == 0 || s.bound > (1u << 22))
        return scan_error(&s, "implausible id bound %u", s.bound);
    s.ids = calloc(s.bound, sizeof *s.ids);
    if (!s.ids)
        return scan_error(&s, "out of memory");
    for (uint32_t i = 0; i < s.bound; i++)
        s.ids[i].binding = s.ids[i].set = s.ids[i].location = -1;
    int r = scan_module(&s, sh, stage);
    free(s.ids);
    free(s.members);
    return r;
}

const char *desc_kind_name(DescKind k)
{
    switch (k) {
    case DESC_UNIFORM: return "a uniform block";
    case DESC_SAMPLER_2D: return "a sampler2D";
    case DESC_SAMPLER_CUBE: return "a samplerCube";
    }
    return "?";
}

/* ------------------------------------------------------ cross-checking */

typedef struct {
    uint32_t binding;
    DescKind kind;
    BindingSource source;
    uint32_t texture;
    const char *what; /* file or option that supplies it, for messages */
    const Blob *blob;
} Supplied;

static const ShaderBinding *find_declared(const Shader *sh, uint32_t binding)
{
    for (uint32_t i = 0; i < sh->binding_count; i++)
        if (sh->bindings[i].binding == binding)
            return &sh->bindings[i];
    return NULL;
}

static void check_uniform_size(App *app, const Blob *blob, const Shader *sh, const ShaderBinding *d)
{
    if (d->kind == DESC_UNIFORM && blob && blob->size < d->block_size)
        app_fail(app, EXIT_INPUT, "%s: %zu bytes, but %s declares a %u-byte uniform block at binding %u",
                 blob->path, blob->size, sh->path, d->block_size, d->binding);
}

/* Everything the options supply, in the order messages report it. */
static uint32_t collect_supplied(App *app, Supplied *sup)
{
    Inputs *in = &app->in;
    const Options *o = &app->opt;
    uint32_t n = 0;
    if (o->vs_uniforms_path)
        sup[n++] = (Supplied){VS_UNIFORMS_BINDING, DESC_UNIFORM, SRC_VS_UNIFORMS, 0, o->vs_uniforms_path,
                              &in->vs_uniforms};
    if (o->fs_uniforms_path)
        sup[n++] = (Supplied){FS_UNIFORMS_BINDING, DESC_UNIFORM, SRC_FS_UNIFORMS, 0, o->fs_uniforms_path,
                              &in->fs_uniforms};
    for (uint32_t i = 0; i < in->texture_count; i++)
        sup[n++] = (Supplied){in->textures[i].binding,
                              in->textures[i].cube ? DESC_SAMPLER_CUBE : DESC_SAMPLER_2D, SRC_TEXTURE, i,
                              in->textures[i].path, NULL};
    if (in->have_shadow)
        sup[n++] = (Supplied){(uint32_t)o->shadow_binding, DESC_SAMPLER_2D, SRC_SHADOW, 0,
                              "--shadow-binding", NULL};
    return n;
}

static void check_no_duplicates(App *app, const Supplied *sup, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t j = 0; j < i; j++)
            if (sup[i].binding == sup[j].binding)
                app_fail(app, EXIT_INPUT, "%s: binding %u is already supplied by %s", sup[i].what,
                         sup[i].binding, sup[j].what);
}

/* One supplied binding must be declared by a stage, with the same kind
 * there; it becomes a ResolvedBinding of the main pass. */
static void resolve_supplied(App *app, const Supplied *sup)
{
    Inputs *in = &app->in;
    const ShaderBinding *dv = find_declared(&in->vert, sup->binding);
    const ShaderBinding *df = find_declared(&in->frag, sup->binding);
    if (!dv && !df)
        app_fail(app, EXIT_INPUT, "%s: supplies binding %u, but neither %s nor %s declares it",
                 sup->what, sup->binding, in->vert.path, in->frag.path);
    const Shader *shs[2] = {&in->vert, &in->frag};
    const ShaderBinding *ds[2] = {dv, df};
    for (int k = 0; k < 2; k++) {
        if (!ds[k])
            continue;
        if (ds[k]->kind != sup->kind)
            app_fail(app, EXIT_INPUT, "%s: supplies %s at binding %u, but %s declares %s there",
                     sup->what, desc_kind_name(sup->kind), sup->binding, shs[k]->path,
                     desc_kind_name(ds[k]->kind));
        check_uniform_size(app, sup->blob, shs[k], ds[k]);
    }
    in->bindings[in->binding_count++] = (ResolvedBinding){
        .binding = sup->binding, .kind = sup->kind, .in_vertex = dv != NULL,
        .in_fragment = df != NULL, .source = sup->source, .texture = sup->texture};
}

static void check_declared_are_supplied(App *app, const Supplied *sup, uint32_t n)
{
    const Shader *shs[2] = {&app->in.vert, &app->in.frag};
    for (int k = 0; k < 2; k++)
        for (uint32_t i = 0; i < shs[k]->binding_count; i++) {
            const ShaderBinding *d = &shs[k]->bindings[i];
            uint32_t j = 0;
            while (j < n && sup[j].binding != d->binding)
                j++;
            if (j == n)
                app_fail(app, EXIT_INPUT,
                         "%s: declares %s at binding %u, but no input supplies it "
                         "(binding %d: --vs-uniforms, %d: --fs-uniforms, others: --texture/--shadow-binding)",
                         shs[k]->path, desc_kind_name(d->kind), d->binding, VS_UNIFORMS_BINDING,
                         FS_UNIFORMS_BINDING);
        }
}

static void check_shadow_bindings(App *app)
{
    const Options *o = &app->opt;
    const Shader *sv = &app->in.shadow_vert;
    for (uint32_t i = 0; i < sv->binding_count; i++) {
        const ShaderBinding *d = &sv->bindings[i];
        if (d->binding != SHADOW_UNIFORMS_BINDING || d->kind != DESC_UNIFORM)
            app_fail(app, EXIT_INPUT, "%s: declares %s at binding %u; the shadow pass only supplies "
                     "a uniform block at binding %d", sv->path, desc_kind_name(d->kind), d->binding,
                     SHADOW_UNIFORMS_BINDING);
        if (!o->shadow_uniforms_path)
            app_fail(app, EXIT_INPUT, "%s: declares a uniform block at binding %d, but no "
                     "--shadow-uniforms was given", sv->path, SHADOW_UNIFORMS_BINDING);
        check_uniform_size(app, &app->in.shadow_uniforms, sv, d);
    }
    if (o->shadow_uniforms_path && !find_declared(sv, SHADOW_UNIFORMS_BINDING))
        app_fail(app, EXIT_INPUT, "%s: supplies binding %d, but %s declares no uniform block",
                 o->shadow_uniforms_path, SHADOW_UNIFORMS_BINDING, sv->path);
}

static void resolve_bindings(App *app)
{
    Supplied sup[MAX_BINDINGS + 3];
    uint32_t n = collect_supplied(app, sup);
    check_no_duplicates(app, sup, n);
    for (uint32_t i = 0; i < n; i++)
        resolve_supplied(app, &sup[i]);
    check_declared_are_supplied(app, sup, n);
    if (app->in.have_shadow)
        check_shadow_bindings(app);
}

void inputs_load(App *app)
{
    const Options *o = &app->opt;
    Inputs *in = &app->in;
    load_shader(app, o->vert_path, STAGE_VERTEX, &in->vert);
    load_shader(app, o->frag_path, STAGE_FRAGMENT, &in->frag);
    load_mesh(app, o->mesh_path, &in->mesh);
    if (o->vs_uniforms_path)
        load_blob(app, o->vs_uniforms_path, &in->vs_uniforms);
    if (o->fs_uniforms_path)
        load_blob(app, o->fs_uniforms_path, &in->fs_uniforms);
    for (uint32_t i = 0; i < o->texture_count; i++) {
        load_texture(app, &o->textures[i], &in->textures[i]);
        in->texture_count = i + 1;
    }
    if (o->shadow_vert_path) {
        in->have_shadow = 1;
        load_shader(app, o->shadow_vert_path, STAGE_VERTEX, &in->shadow_vert);
        if (o->shadow_uniforms_path)
            load_blob(app, o->shadow_uniforms_path, &in->shadow_uniforms);
    }
    resolve_bindings(app);
}

void inputs_free(Inputs *in)
{
    free(in->mesh.vertices);
    free(in->mesh.indices);
    free(in->vert.words);
    free(in->frag.words);
    free(in->shadow_vert.words);
    free(in->vs_uniforms.data);
    free(in->fs_uniforms.data);
    free(in->shadow_uniforms.data);
    for (uint32_t i = 0; i < MAX_TEXTURES; i++)
        free(in->textures[i].texels);
    memset(in, 0, sizeof *in);
}
