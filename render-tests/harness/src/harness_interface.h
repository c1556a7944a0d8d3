/* The harness interface: the vertex layout, the descriptor bindings, the
 * file headers, the timings file, the stdout lines and the exit codes that
 * weaver-render shares with the Java side (org.shadeweaver.render) and the
 * Python scripts (which read ../harness_interface.json). Every number in
 * the files is little endian.
 *
 * GENERATED from render-tests/src/main/java/org/shadeweaver/render/HarnessInterface.java: do not edit.
 * Change the description there and regenerate with
 *   mvn -B -o -q -pl atoms,weaver-core,render-tests -am test -Dtest=HarnessInterfaceTest -Dsurefire.failIfNoSpecifiedTests=false -Dweaver.update=true
 * (HarnessInterfaceTest fails while this file is stale). */
#ifndef WEAVER_HARNESS_INTERFACE_H
#define WEAVER_HARNESS_INTERFACE_H

/* --------------------------------------------------------- vertex layout */
/* One interleaved vertex buffer of floats, by location:
 *   0 aPosition  vec3 bytes  0-11  position
 *   1 aNormal    vec3 bytes 12-23  unit normal
 *   2 aTangent   vec4 bytes 24-39  unit tangent, handedness in w
 *   3 aTexCoord  vec2 bytes 40-47  texture coordinate */
#define VERTEX_FLOATS 12
#define VERTEX_STRIDE 48 /* bytes */
#define VERTEX_ATTRIBUTES 4
/* By location; the formats need <vulkan/vulkan.h>. */
#define VERTEX_ATTRIBUTE_OFFSETS {0, 12, 24, 40}
#define VERTEX_ATTRIBUTE_FORMATS \
    {VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32_SFLOAT}
#define INDEX_BYTES 4 /* u32, a triangle list */

/* -------------------------------------------------------------- bindings */
#define DESCRIPTOR_SET 0 /* of every resource */
#define VS_UNIFORMS_BINDING 0 /* --vs-uniforms */
#define FS_UNIFORMS_BINDING 1 /* --fs-uniforms */
#define FIRST_SAMPLER_BINDING 2 /* the weaver's samplers; any free binding works */
#define SHADOW_UNIFORMS_BINDING 0 /* --shadow-uniforms, in the shadow pass's set */

/* ----------------------------------------------------------------- files */
/* mesh: "WVMESH1\0", u32 vertexCount, u32 indexCount;
 * then vertexCount vertices of VERTEX_STRIDE bytes, then indexCount u32 indices (a triangle list). */
#define MESH_MAGIC "WVMESH1\0"
#define MESH_MAGIC_BYTES 8
#define MESH_MAGIC_TEXT "\"WVMESH1\\0\"" /* as messages quote it */
#define MESH_VERTEX_COUNT_OFFSET 8
#define MESH_INDEX_COUNT_OFFSET 12
#define MESH_HEADER_BYTES 16
/* texture: "WVTEX1\0\0", u32 width, u32 height, u32 layers;
 * then width*height*layers RGBA float texels, layer by layer, rows top to bottom. */
#define TEXTURE_MAGIC "WVTEX1\0\0"
#define TEXTURE_MAGIC_BYTES 8
#define TEXTURE_MAGIC_TEXT "\"WVTEX1\\0\\0\"" /* as messages quote it */
#define TEXTURE_WIDTH_OFFSET 8
#define TEXTURE_HEIGHT_OFFSET 12
#define TEXTURE_LAYERS_OFFSET 16
#define TEXTURE_HEADER_BYTES 20
/* image: "WVIMG1\0\0", u32 width, u32 height;
 * then width*height RGBA float pixels, rows top to bottom. */
#define IMAGE_MAGIC "WVIMG1\0\0"
#define IMAGE_MAGIC_BYTES 8
#define IMAGE_MAGIC_TEXT "\"WVIMG1\\0\\0\"" /* as messages quote it */
#define IMAGE_WIDTH_OFFSET 8
#define IMAGE_HEIGHT_OFFSET 12
#define IMAGE_HEADER_BYTES 16
#define TEXEL_BYTES 16 /* RGBA float: texture texels and image pixels */
#define TEXEL_FORMAT VK_FORMAT_R32G32B32A32_SFLOAT
#define TEXTURE_LAYERS_2D 1
#define TEXTURE_LAYERS_CUBE 6 /* +X, -X, +Y, -Y, +Z, -Z */
/* --vs-uniforms, --fs-uniforms, --shadow-uniforms: the std140 block's bytes, no header. */

/* ---------------------------------------------------------- timings file */
#define TIMINGS_FRAME_LINE "frame %u cpu_ms %.6f gpu_ms %.6f\n"
#define TIMINGS_FRAME_LINE_NO_GPU "frame %u cpu_ms %.6f gpu_ms -1\n"
#define TIMINGS_MEDIAN_LINE "median_cpu_ms %.6f\n"

/* ---------------------------------------------------------- stdout lines */
#define OUTPUT_DEVICE "device: " /* the device, its driver and API versions */
#define OUTPUT_DRIVER_INFO "driver-info: " /* the driver's own description, when it gives one */
#define OUTPUT_NONFINITE "nonfinite: " /* how many floats of the image are NaN or infinite */

/* ------------------------------------------------------- --control lines */
/* --window --control: commands on stdin, events on stdout, one a line. */
#define CONTROL_LOAD "load " /* stdin: load FILE: replace every input with the arguments in FILE, one a line */
#define CONTROL_CAPTURE "capture " /* stdin: capture FILE: write the next presented swapchain image to FILE */
#define CONTROL_QUIT "quit" /* stdin: close the window and exit as without --control */
#define CONTROL_LOADED "loaded " /* stdout: loaded FILE|command-line: a picture of these inputs is presented */
#define CONTROL_CAPTURED "captured " /* stdout: captured FILE srgb|linear: FILE holds the presented picture */
#define CONTROL_ORBIT "orbit " /* stdout: orbit DX DY: dragged DX, DY pixels with the left button */
#define CONTROL_ZOOM "zoom " /* stdout: zoom STEPS: the scroll wheel turned STEPS */
#define CONTROL_KEY "key " /* stdout: key NAME: a key was pressed (A-Z, 0-9, SPACE, ESCAPE) */
#define CONTROL_LINE_MAX 4096 /* bytes of one command, newline included */
#define CONTROL_ARGS_FILE_MAX 1048576 /* bytes of a load FILE */
#define CONTROL_ARGS_MAX 256 /* arguments in a load FILE */

/* ------------------------------------------------------------ exit codes */
enum {
    EXIT_OK = 0, /* ok */
    EXIT_INPUT = 1, /* bad input */
    EXIT_USAGE = 2, /* bad usage */
    EXIT_VULKAN = 3, /* Vulkan failure */
    EXIT_MISSING = 4, /* missing layer/driver */
    EXIT_VALIDATION = 5, /* validation messages */
};
/* The usage text's list of them. */
#define EXIT_CODES_TEXT \
    "exit codes: 0 ok, 1 bad input, 2 bad usage, 3 Vulkan failure, 4 missing layer/driver,\n" \
    "            5 validation messages\n"

#endif
