#include "readback.h"

#include "app.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

float *readback_color(App *app)
{
    Offscreen *off = &app->off;
    uint32_t w = app->opt.width, h = app->opt.height;
    VkDeviceSize bytes = (VkDeviceSize)w * h * TEXEL_BYTES;
    /* Copying to a buffer rather than mapping a linear image sidesteps
     * rowPitch: bufferRowLength = 0 means rows are packed back to back. */
    buffer_create(app, &off->readback, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT);

    VkCommandBuffer cmd = one_shot_begin(app);
    VkBufferImageCopy region = {
        .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .imageExtent = {w, h, 1},
    };
    vkCmdCopyImageToBuffer(cmd, off->color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, off->readback.buffer, 1,
                           &region);
    VkBufferMemoryBarrier to_host = {
        .sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = VK_ACCESS_HOST_READ_BIT,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .buffer = off->readback.buffer,
        .offset = 0,
        .size = VK_WHOLE_SIZE,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, NULL, 1, &to_host, 0,
                         NULL);
    one_shot_submit(app, cmd);

    float *pixels = malloc(bytes);
    if (!pixels)
        app_fail(app, EXIT_VULKAN, "out of memory for a %ux%u readback", w, h);
    memcpy(pixels, off->readback.mapped, bytes);
    return pixels;
}

size_t count_nonfinite(const float *values, size_t count)
{
    size_t n = 0;
    for (size_t i = 0; i < count; i++)
        n += !isfinite(values[i]);
    return n;
}

static void put_le32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

void write_image(App *app, const char *path, const float *pixels, uint32_t width, uint32_t height)
{
    uint8_t header[IMAGE_HEADER_BYTES];
    memcpy(header, IMAGE_MAGIC, IMAGE_MAGIC_BYTES);
    put_le32(header + IMAGE_WIDTH_OFFSET, width);
    put_le32(header + IMAGE_HEIGHT_OFFSET, height);
    FILE *f = fopen(path, "wb");
    if (!f)
        app_fail(app, EXIT_INPUT, "%s: cannot write image: %s", path, strerror(errno));
    size_t count = (size_t)width * height * 4;
    int ok = fwrite(header, 1, sizeof header, f) == sizeof header &&
             fwrite(pixels, sizeof *pixels, count, f) == count;
    ok = (fclose(f) == 0) && ok;
    if (!ok)
        app_fail(app, EXIT_INPUT, "%s: write error: %s", path, strerror(errno));
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void write_timings(App *app, const char *path, const double *cpu_ms, const double *gpu_ms, uint32_t frames)
{
    FILE *f = fopen(path, "w");
    if (!f)
        app_fail(app, EXIT_INPUT, "%s: cannot write timings: %s", path, strerror(errno));
    for (uint32_t i = 0; i < frames; i++) {
        if (gpu_ms[i] < 0)
            fprintf(f, TIMINGS_FRAME_LINE_NO_GPU, i, cpu_ms[i]);
        else
            fprintf(f, TIMINGS_FRAME_LINE, i, cpu_ms[i], gpu_ms[i]);
    }
    double *sorted = malloc((frames ? frames : 1) * sizeof *sorted);
    if (!sorted) {
        fclose(f);
        app_fail(app, EXIT_VULKAN, "out of memory");
    }
    memcpy(sorted, cpu_ms, frames * sizeof *sorted);
    qsort(sorted, frames, sizeof *sorted, compare_double);
    double median = frames == 0 ? 0.0
                    : frames % 2 ? sorted[frames / 2]
                                 : 0.5 * (sorted[frames / 2 - 1] + sorted[frames / 2]);
    free(sorted);
    fprintf(f, TIMINGS_MEDIAN_LINE, median);
    if (fclose(f) != 0)
        app_fail(app, EXIT_INPUT, "%s: write error: %s", path, strerror(errno));
}
