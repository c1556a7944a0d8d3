/* GPU resources for the offscreen render: buffers, textures, the optional
 * shadow pre-pass, the main pass, and the timed frame loop. */
#ifndef WEAVER_OFFSCREEN_H
#define WEAVER_OFFSCREEN_H

#include <vulkan/vulkan.h>

#include "inputs.h"

struct App;

typedef struct {
    VkBuffer buffer;
    VkDeviceMemory memory;
    VkDeviceSize size;
    void *mapped;
} Buffer;

typedef struct {
    VkImage image;
    VkDeviceMemory memory;
    VkImageView view;
    VkSampler sampler;
} Image;

typedef struct {
    VkRenderPass render_pass;
    VkFramebuffer framebuffer;
    VkShaderModule vert, frag;
    VkDescriptorSetLayout set_layout; /* null when the pass has no bindings */
    VkDescriptorSet set;
    VkPipelineLayout pipeline_layout;
    VkPipeline pipeline;
    uint32_t width, height;
} Pass;

typedef struct {
    Buffer vertices, indices, vs_ubo, fs_ubo, shadow_ubo, readback;
    Image textures[MAX_TEXTURES];
    Image color, depth, shadow;
    Pass main, shadow_pass;
    VkDescriptorPool descriptor_pool;
    VkQueryPool query_pool; /* null when the queue has no timestamps */
    VkCommandBuffer frame_cmd;
    VkFence fence;
    double *cpu_ms, *gpu_ms;
    uint32_t frames_done;
} Offscreen;

/* Host-visible, coherent, persistently mapped buffer; `extra` picks e.g.
 * HOST_CACHED when available. */
void buffer_create(struct App *app, Buffer *b, VkDeviceSize size, VkBufferUsageFlags usage,
                   VkMemoryPropertyFlags extra);

/* Synchronous helpers for uploads and readback. */
VkCommandBuffer one_shot_begin(struct App *app);
void one_shot_submit(struct App *app, VkCommandBuffer cmd);

void offscreen_create(struct App *app);
void offscreen_run_frames(struct App *app);
void offscreen_destroy(struct App *app);

#endif
