/* Copying the colour target back to the host and writing the output files. */
#ifndef WEAVER_READBACK_H
#define WEAVER_READBACK_H

#include <stddef.h>
#include <stdint.h>

struct App;

/* Copies the colour target (TRANSFER_SRC layout after the frame loop) into
 * a tightly packed host buffer; returns width*height*4 floats, top row first.
 * The caller frees it. */
float *readback_color(struct App *app);

size_t count_nonfinite(const float *values, size_t count);

void write_image(struct App *app, const char *path, const float *pixels, uint32_t width, uint32_t height);
void write_timings(struct App *app, const char *path, const double *cpu_ms, const double *gpu_ms,
                   uint32_t frames);

#endif
