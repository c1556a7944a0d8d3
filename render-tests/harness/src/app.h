/* The whole program state lives in one App so that a single cleanup path can
 * tear down whatever was created, from any error point, before exiting. */
#ifndef WEAVER_APP_H
#define WEAVER_APP_H

#include "harness_interface.h" /* EXIT_OK, EXIT_INPUT, ... */
#include "inputs.h"
#include "vk_context.h"
#include "offscreen.h"
#include "control.h"

typedef enum { DEVICE_LAVAPIPE, DEVICE_ANY, DEVICE_INDEX } DeviceChoice;

typedef struct {
    const char *vert_path, *frag_path, *mesh_path, *out_path;
    const char *vs_uniforms_path, *fs_uniforms_path;
    const char *shadow_vert_path, *shadow_uniforms_path;
    uint32_t shadow_size;
    int shadow_size_given;
    int shadow_binding; /* -1: no shadow pass */
    TextureArg textures[MAX_TEXTURES];
    uint32_t texture_count;
    uint32_t width, height, frames;
    int frames_given;
    float clear[4];
    const char *timings_path;
    DeviceChoice device;
    uint32_t device_index;
    int validation;
    int window;
    int control; /* --control: commands on stdin (with --window) */
} Options;

typedef struct App {
    Options opt;
    Inputs in;
    VkCtx vk;
    Offscreen off;
    struct Preview *preview; /* --window only; opaque so GLFW stays in preview.c */
    Control control;         /* --control only */
} App;

/* Prints "weaver-render: error: <msg>", releases everything and exits. */
_Noreturn void app_fail(App *app, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* --control's load: frees the inputs and the offscreen pass, parses the
 * arguments in args_path as the command line's and loads and creates them
 * anew. The window, the device, the image size and --validation stay. */
void app_reload(App *app, const char *args_path);

/* Releases every resource that was created so far; safe to call at any point. */
void app_destroy(App *app);

#endif
