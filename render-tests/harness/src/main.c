/* weaver-render: renders one mesh offscreen with caller-supplied SPIR-V,
 * uniforms and textures, and writes a float image plus frame timings. */
#include "app.h"
#include "readback.h"
#ifdef WEAVER_HAVE_PREVIEW
#include "preview.h"
#endif

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage_text[] =
    "usage: weaver-render --vert V.spv --frag F.spv --mesh MESH.bin --out IMAGE.rgba32f\n"
    "                     [--vs-uniforms VS.bin] [--fs-uniforms FS.bin]\n"
    "                     [--texture BINDING:2d:FILE.tex] [--texture BINDING:cube:FILE.tex] ...\n"
    "                     [--shadow-vert S.spv --shadow-uniforms S.bin --shadow-size N --shadow-binding B]\n"
    "                     [--width W] [--height H] [--frames N] [--clear R,G,B,A]\n"
    "                     [--timings TIMINGS.txt] [--device lavapipe|any|INDEX] [--validation]\n"
#ifdef WEAVER_HAVE_PREVIEW
    "                     [--window [--control]]\n"
#endif
    EXIT_CODES_TEXT;

_Noreturn void app_fail(App *app, int code, const char *fmt, ...)
{
    va_list ap;
    fflush(stdout);
    fputs("weaver-render: error: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    if (code == EXIT_USAGE)
        fputs(usage_text, stderr);
    app_destroy(app);
    exit(code);
}

void app_destroy(App *app)
{
    offscreen_destroy(app);
#ifdef WEAVER_HAVE_PREVIEW
    preview_destroy_swapchain(app); /* needs the device */
#endif
    vk_context_destroy(&app->vk);
#ifdef WEAVER_HAVE_PREVIEW
    preview_destroy_window(app); /* after the surface is gone */
#endif
    inputs_free(&app->in);
    control_free(&app->control);
}

/* ------------------------------------------------------------ parsing */

/* Decimal digits only: strtoull alone would also take leading white space,
 * a sign, and " -1" as 2^64 - 1. */
static uint32_t parse_u32(App *app, const char *opt, const char *s, uint32_t min, uint32_t max)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || end == s || *end || !(s[0] >= '0' && s[0] <= '9') || v < min || v > max)
        app_fail(app, EXIT_USAGE, "%s: expected an integer in [%u, %u], got \"%s\"", opt, min, max, s);
    return (uint32_t)v;
}

static void parse_clear(App *app, const char *s)
{
    const char *p = s;
    for (int i = 0; i < 4; i++) {
        char *end;
        errno = 0;
        float v = strtof(p, &end);
        if (errno || end == p || (i < 3 ? *end != ',' : *end != 0))
            app_fail(app, EXIT_USAGE, "--clear: expected R,G,B,A floats, got \"%s\"", s);
        app->opt.clear[i] = v;
        p = end + 1;
    }
}

static void parse_texture(App *app, const char *s)
{
    Options *o = &app->opt;
    if (o->texture_count == MAX_TEXTURES)
        app_fail(app, EXIT_USAGE, "--texture: at most %d textures", MAX_TEXTURES);
    const char *c1 = strchr(s, ':');
    const char *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2 || c2[1] == 0)
        app_fail(app, EXIT_USAGE, "--texture: expected BINDING:2d:FILE or BINDING:cube:FILE, got \"%s\"", s);
    char binding[16];
    size_t blen = (size_t)(c1 - s);
    if (blen == 0 || blen >= sizeof binding)
        app_fail(app, EXIT_USAGE, "--texture: bad binding in \"%s\"", s);
    memcpy(binding, s, blen);
    binding[blen] = 0;
    TextureArg *t = &o->textures[o->texture_count];
    t->binding = parse_u32(app, "--texture", binding, 0, 1023);
    size_t klen = (size_t)(c2 - c1 - 1);
    if (klen == 2 && strncmp(c1 + 1, "2d", 2) == 0)
        t->cube = 0;
    else if (klen == 4 && strncmp(c1 + 1, "cube", 4) == 0)
        t->cube = 1;
    else
        app_fail(app, EXIT_USAGE, "--texture: kind must be 2d or cube in \"%s\"", s);
    t->path = c2 + 1;
    o->texture_count++;
}

static void set_defaults(Options *o)
{
    o->width = o->height = 256;
    o->frames = 1;
    o->clear[3] = 1.0f;
    o->shadow_binding = -1;
    o->shadow_size = 1024;
    o->device = DEVICE_LAVAPIPE;
}

static _Noreturn void print_version(void)
{
    printf("weaver-render 1.0 (spirv-validation: %s, preview: %s)\n",
#ifdef WEAVER_HAVE_SPIRV_TOOLS
           "spirv-tools",
#else
           "scan-only",
#endif
#ifdef WEAVER_HAVE_PREVIEW
           "glfw");
#else
           "none");
#endif
    exit(EXIT_OK);
}

/* Options without a value; returns 1 if arg was one of them. */
static int parse_flag(App *app, const char *arg)
{
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        fputs(usage_text, stdout);
        exit(EXIT_OK);
    }
    if (strcmp(arg, "--version") == 0)
        print_version();
    if (strcmp(arg, "--validation") == 0) {
        app->opt.validation = 1;
        return 1;
    }
    if (strcmp(arg, "--window") == 0) {
#ifdef WEAVER_HAVE_PREVIEW
        app->opt.window = 1;
        return 1;
#else
        app_fail(app, EXIT_USAGE, "--window: this build has no GLFW preview");
#endif
    }
    if (strcmp(arg, "--control") == 0) {
        app->opt.control = 1;
        return 1;
    }
    return 0;
}

static int is_valued_option(const char *arg)
{
    static const char *const valued[] = {
        "--vert", "--frag", "--mesh", "--out", "--vs-uniforms", "--fs-uniforms", "--texture",
        "--shadow-vert", "--shadow-uniforms", "--shadow-size", "--shadow-binding", "--width", "--height",
        "--frames", "--clear", "--timings", "--device", NULL};
    int known = 0;
    for (int k = 0; valued[k]; k++)
        known |= strcmp(arg, valued[k]) == 0;
    return known;
}

static void parse_device(App *app, const char *arg, const char *v)
{
    Options *o = &app->opt;
    if (!strcmp(v, "lavapipe")) o->device = DEVICE_LAVAPIPE;
    else if (!strcmp(v, "any")) o->device = DEVICE_ANY;
    else { o->device = DEVICE_INDEX; o->device_index = parse_u32(app, arg, v, 0, 1023); }
}

/* arg is one of is_valued_option's names, v its value. */
static void parse_valued(App *app, const char *arg, const char *v)
{
    Options *o = &app->opt;
    if (!strcmp(arg, "--vert")) o->vert_path = v;
    else if (!strcmp(arg, "--frag")) o->frag_path = v;
    else if (!strcmp(arg, "--mesh")) o->mesh_path = v;
    else if (!strcmp(arg, "--out")) o->out_path = v;
    else if (!strcmp(arg, "--vs-uniforms")) o->vs_uniforms_path = v;
    else if (!strcmp(arg, "--fs-uniforms")) o->fs_uniforms_path = v;
    else if (!strcmp(arg, "--texture")) parse_texture(app, v);
    else if (!strcmp(arg, "--shadow-vert")) o->shadow_vert_path = v;
    else if (!strcmp(arg, "--shadow-uniforms")) o->shadow_uniforms_path = v;
    else if (!strcmp(arg, "--shadow-size")) { o->shadow_size = parse_u32(app, arg, v, 1, 16384); o->shadow_size_given = 1; }
    else if (!strcmp(arg, "--shadow-binding")) o->shadow_binding = (int)parse_u32(app, arg, v, 0, 1023);
    else if (!strcmp(arg, "--width")) o->width = parse_u32(app, arg, v, 1, 16384);
    else if (!strcmp(arg, "--height")) o->height = parse_u32(app, arg, v, 1, 16384);
    else if (!strcmp(arg, "--frames")) { o->frames = parse_u32(app, arg, v, 1, 1000000); o->frames_given = 1; }
    else if (!strcmp(arg, "--clear")) parse_clear(app, v);
    else if (!strcmp(arg, "--timings")) o->timings_path = v;
    else if (!strcmp(arg, "--device")) parse_device(app, arg, v);
}

static void check_required(App *app)
{
    const Options *o = &app->opt;
    const char *missing = !o->vert_path ? "--vert" : !o->frag_path ? "--frag" : !o->mesh_path ? "--mesh"
                        : !o->out_path ? "--out" : NULL;
    if (missing)
        app_fail(app, EXIT_USAGE, "missing required option %s", missing);
    int shadow_any = o->shadow_vert_path || o->shadow_uniforms_path || o->shadow_size_given || o->shadow_binding >= 0;
    if (shadow_any && (!o->shadow_vert_path || o->shadow_binding < 0))
        app_fail(app, EXIT_USAGE, "the shadow pre-pass needs both --shadow-vert and --shadow-binding");
    if (o->control && !o->window)
        app_fail(app, EXIT_USAGE, "--control needs --window");
}

static void parse_args(App *app, int argc, char **argv)
{
    set_defaults(&app->opt);
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (parse_flag(app, arg))
            continue;
        if (strncmp(arg, "--", 2) != 0)
            app_fail(app, EXIT_USAGE, "unexpected argument \"%s\"", arg);
        if (!is_valued_option(arg))
            app_fail(app, EXIT_USAGE, "unknown option \"%s\"", arg);
        if (i + 1 >= argc)
            app_fail(app, EXIT_USAGE, "%s needs a value", arg);
        parse_valued(app, arg, argv[++i]);
    }
    check_required(app);
}

void app_reload(App *app, const char *args_path)
{
    Options before = app->opt;
    char err[CONTROL_LINE_MAX + 128];
    int argc;
    offscreen_destroy(app); /* waits for the device first */
    inputs_free(&app->in);
    if (control_read_args(&app->control, args_path, &argc, err, sizeof err) != 0)
        app_fail(app, EXIT_INPUT, "%s", err);
    memset(&app->opt, 0, sizeof app->opt);
    parse_args(app, argc, app->control.args);
    app->opt.window = app->opt.control = 1;
    app->opt.validation = before.validation; /* the instance and device were made with these */
    app->opt.device = before.device;
    app->opt.device_index = before.device_index;
    if (app->opt.width != before.width || app->opt.height != before.height)
        app_fail(app, EXIT_USAGE, "%s: the size must stay %ux%u in a window", args_path, before.width,
                 before.height);
    inputs_load(app);
    offscreen_create(app);
}

/* -------------------------------------------------------------- main */

int main(int argc, char **argv)
{
    static App app; /* static: zeroed, and large arrays stay off the stack */
    setvbuf(stdout, NULL, _IOLBF, 0);
    parse_args(&app, argc, argv);
    /* Inputs are fully checked before any Vulkan object exists, so bad
     * files fail fast and identically on every machine. */
    inputs_load(&app);
#ifdef WEAVER_HAVE_PREVIEW
    if (app.opt.window)
        preview_prepare(&app);
#endif
    vk_context_create(&app);

    char description[512];
    vk_describe_device(&app.vk, description, sizeof description);
    printf(OUTPUT_DEVICE "%s\n", description);
    if (app.vk.driver_info[0])
        printf(OUTPUT_DRIVER_INFO "%s\n", app.vk.driver_info);

    offscreen_create(&app);
#ifdef WEAVER_HAVE_PREVIEW
    if (app.opt.window)
        preview_run(&app); /* renders until the window closes; the last frame is written below */
    else
#endif
        offscreen_run_frames(&app);
    float *pixels = readback_color(&app);
    size_t count = (size_t)app.opt.width * app.opt.height * 4;
    printf(OUTPUT_NONFINITE "%zu\n", count_nonfinite(pixels, count));
    write_image(&app, app.opt.out_path, pixels, app.opt.width, app.opt.height);
    free(pixels);
    if (app.opt.timings_path && !app.opt.window)
        write_timings(&app, app.opt.timings_path, app.off.cpu_ms, app.off.gpu_ms, app.off.frames_done);

    app_destroy(&app);
    if (app.vk.validation_messages) {
        fprintf(stderr, "weaver-render: error: %u validation message(s)\n", app.vk.validation_messages);
        return EXIT_VALIDATION;
    }
    return EXIT_OK;
}
