#include "app.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

#define COLOR_FORMAT TEXEL_FORMAT /* the output image's pixels and the textures' texels */
#define DEPTH_FORMAT VK_FORMAT_D32_SFLOAT

/* ------------------------------------------------------------- helpers */

void buffer_create(App *app, Buffer *b, VkDeviceSize size, VkBufferUsageFlags usage,
                   VkMemoryPropertyFlags extra)
{
    VkDevice dev = app->vk.device;
    VkBufferCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
        .size = size,
        .usage = usage,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
    };
    VK_CHECK(app, vkCreateBuffer(dev, &info, NULL, &b->buffer));
    b->size = size;
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, b->buffer, &req);
    /* The spec guarantees a HOST_VISIBLE|HOST_COHERENT type for every
     * non-sparse buffer, so mapped buffers work on any device; on lavapipe
     * all memory is host memory anyway. */
    VkMemoryPropertyFlags base = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    int type = vk_find_memory_type(&app->vk, req.memoryTypeBits, base | extra);
    if (type < 0)
        type = vk_find_memory_type(&app->vk, req.memoryTypeBits, base);
    if (type < 0)
        app_fail(app, EXIT_VULKAN, "no host-visible coherent memory type for a buffer");
    VkMemoryAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .allocationSize = req.size,
        .memoryTypeIndex = (uint32_t)type,
    };
    VK_CHECK(app, vkAllocateMemory(dev, &alloc, NULL, &b->memory));
    VK_CHECK(app, vkBindBufferMemory(dev, b->buffer, b->memory, 0));
    VK_CHECK(app, vkMapMemory(dev, b->memory, 0, VK_WHOLE_SIZE, 0, &b->mapped));
}

static void buffer_destroy(VkDevice dev, Buffer *b)
{
    if (b->memory)
        vkFreeMemory(dev, b->memory, NULL); /* implicitly unmaps */
    if (b->buffer)
        vkDestroyBuffer(dev, b->buffer, NULL);
    memset(b, 0, sizeof *b);
}

static void image_create(App *app, Image *img, VkFormat format, uint32_t w, uint32_t h, uint32_t layers,
                         VkImageUsageFlags usage, VkImageAspectFlags aspect, int cube)
{
    VkDevice dev = app->vk.device;
    VkImageCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
        .flags = cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0,
        .imageType = VK_IMAGE_TYPE_2D,
        .format = format,
        .extent = {w, h, 1},
        .mipLevels = 1,
        .arrayLayers = layers,
        .samples = VK_SAMPLE_COUNT_1_BIT,
        .tiling = VK_IMAGE_TILING_OPTIMAL,
        .usage = usage,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
    };
    VK_CHECK(app, vkCreateImage(dev, &info, NULL, &img->image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, img->image, &req);
    int type = vk_find_memory_type(&app->vk, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type < 0)
        type = vk_find_memory_type(&app->vk, req.memoryTypeBits, 0);
    if (type < 0)
        app_fail(app, EXIT_VULKAN, "no memory type for an image");
    VkMemoryAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .allocationSize = req.size,
        .memoryTypeIndex = (uint32_t)type,
    };
    VK_CHECK(app, vkAllocateMemory(dev, &alloc, NULL, &img->memory));
    VK_CHECK(app, vkBindImageMemory(dev, img->image, img->memory, 0));
    VkImageViewCreateInfo view = {
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = img->image,
        .viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D,
        .format = format,
        .subresourceRange = {aspect, 0, 1, 0, layers},
    };
    VK_CHECK(app, vkCreateImageView(dev, &view, NULL, &img->view));
}

static void image_destroy(VkDevice dev, Image *img)
{
    if (img->sampler)
        vkDestroySampler(dev, img->sampler, NULL);
    if (img->view)
        vkDestroyImageView(dev, img->view, NULL);
    if (img->image)
        vkDestroyImage(dev, img->image, NULL);
    if (img->memory)
        vkFreeMemory(dev, img->memory, NULL);
    memset(img, 0, sizeof *img);
}

static void sampler_create(App *app, Image *img, VkFilter filter, VkSamplerAddressMode address)
{
    VkSamplerCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
        .magFilter = filter,
        .minFilter = filter,
        .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
        .addressModeU = address,
        .addressModeV = address,
        .addressModeW = address,
        .maxLod = 0.0f, /* single level: no mipmaps */
        .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK,
    };
    VK_CHECK(app, vkCreateSampler(app->vk.device, &info, NULL, &img->sampler));
}

VkCommandBuffer one_shot_begin(App *app)
{
    VkCommandBufferAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = app->vk.command_pool,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VkCommandBuffer cmd;
    VK_CHECK(app, vkAllocateCommandBuffers(app->vk.device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
    };
    VK_CHECK(app, vkBeginCommandBuffer(cmd, &begin));
    return cmd;
}

void one_shot_submit(App *app, VkCommandBuffer cmd)
{
    VK_CHECK(app, vkEndCommandBuffer(cmd));
    VkSubmitInfo submit = {
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
        .commandBufferCount = 1,
        .pCommandBuffers = &cmd,
    };
    VK_CHECK(app, vkQueueSubmit(app->vk.queue, 1, &submit, VK_NULL_HANDLE));
    VK_CHECK(app, vkQueueWaitIdle(app->vk.queue));
    vkFreeCommandBuffers(app->vk.device, app->vk.command_pool, 1, &cmd);
}

static void require_format(App *app, VkFormat format, VkFormatFeatureFlags want, const char *what)
{
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(app->vk.physical, format, &props);
    if ((props.optimalTilingFeatures & want) != want)
        app_fail(app, EXIT_VULKAN, "device %s lacks format features 0x%x for %s (has 0x%x)",
                 app->vk.props.deviceName, (unsigned)want, what, (unsigned)props.optimalTilingFeatures);
}

static void check_limits(App *app)
{
    const VkPhysicalDeviceLimits *l = &app->vk.props.limits;
    const Options *o = &app->opt;
    if (o->width > l->maxImageDimension2D || o->height > l->maxImageDimension2D ||
        o->width > l->maxFramebufferWidth || o->height > l->maxFramebufferHeight)
        app_fail(app, EXIT_INPUT, "--width/--height %ux%u exceed the device limit %u", o->width, o->height,
                 l->maxFramebufferWidth < l->maxImageDimension2D ? l->maxFramebufferWidth
                                                                 : l->maxImageDimension2D);
    if (app->in.have_shadow && (o->shadow_size > l->maxImageDimension2D || o->shadow_size > l->maxFramebufferWidth ||
                                o->shadow_size > l->maxFramebufferHeight))
        app_fail(app, EXIT_INPUT, "--shadow-size %u exceeds the device limit", o->shadow_size);
    for (uint32_t i = 0; i < app->in.texture_count; i++) {
        const Texture *t = &app->in.textures[i];
        uint32_t max = t->cube ? l->maxImageDimensionCube : l->maxImageDimension2D;
        if (t->width > max || t->height > max)
            app_fail(app, EXIT_INPUT, "%s: %ux%u exceeds the device limit %u", t->path, t->width, t->height, max);
    }
    const Blob *blobs[3] = {&app->in.vs_uniforms, &app->in.fs_uniforms, &app->in.shadow_uniforms};
    for (int i = 0; i < 3; i++)
        if (blobs[i]->data && blobs[i]->size > l->maxUniformBufferRange)
            app_fail(app, EXIT_INPUT, "%s: %zu bytes exceeds maxUniformBufferRange %u", blobs[i]->path,
                     blobs[i]->size, l->maxUniformBufferRange);
}

/* --------------------------------------------------------------- uploads */

static void upload_texture(App *app, const Texture *t, Image *img)
{
    VkDeviceSize bytes = (VkDeviceSize)t->width * t->height * t->layers * TEXEL_BYTES;
    image_create(app, img, COLOR_FORMAT, t->width, t->height, t->layers,
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_COLOR_BIT, t->cube);
    sampler_create(app, img, VK_FILTER_LINEAR,
                   t->cube ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_REPEAT);

    Buffer staging = {0};
    buffer_create(app, &staging, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, 0);
    memcpy(staging.mapped, t->texels, bytes);

    VkCommandBuffer cmd = one_shot_begin(app);
    VkImageSubresourceRange range = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, t->layers};
    VkImageMemoryBarrier to_dst = {
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER,
        .srcAccessMask = 0,
        .dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
        .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
        .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = img->image,
        .subresourceRange = range,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, NULL, 0,
                         NULL, 1, &to_dst);
    /* Layers are stored back to back and rows tightly, which is exactly
     * what bufferRowLength = bufferImageHeight = 0 means. */
    VkBufferImageCopy region = {
        .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, t->layers},
        .imageExtent = {t->width, t->height, 1},
    };
    vkCmdCopyBufferToImage(cmd, staging.buffer, img->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    VkImageMemoryBarrier to_read = to_dst;
    to_read.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_read.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    to_read.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_read.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, NULL,
                         0, NULL, 1, &to_read);
    one_shot_submit(app, cmd);
    buffer_destroy(app->vk.device, &staging);
}

static void upload_buffer(App *app, Buffer *b, const void *data, size_t size, VkBufferUsageFlags usage)
{
    buffer_create(app, b, size, usage, 0);
    memcpy(b->mapped, data, size);
}

/* ----------------------------------------------------------- pipelines */

static VkShaderModule shader_module(App *app, const Shader *sh)
{
    VkShaderModuleCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
        .codeSize = sh->word_count * 4,
        .pCode = sh->words,
    };
    VkShaderModule m;
    VK_CHECK(app, vkCreateShaderModule(app->vk.device, &info, NULL, &m));
    return m;
}

static VkAttachmentDescription depth_attachment(VkAttachmentStoreOp store, VkImageLayout final_layout)
{
    return (VkAttachmentDescription){
        .format = DEPTH_FORMAT,
        .samples = VK_SAMPLE_COUNT_1_BIT,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        .storeOp = store,
        .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
        .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
        .finalLayout = final_layout,
    };
}

#define FRAGMENT_TESTS (VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT)

static void create_render_pass(App *app, Pass *pass, const VkAttachmentDescription *attachments, uint32_t n,
                               const VkSubpassDescription *subpass, const VkSubpassDependency deps[2])
{
    VkRenderPassCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
        .attachmentCount = n,
        .pAttachments = attachments,
        .subpassCount = 1,
        .pSubpasses = subpass,
        .dependencyCount = 2,
        .pDependencies = deps,
    };
    VK_CHECK(app, vkCreateRenderPass(app->vk.device, &info, NULL, &pass->render_pass));
}

/* Colour + depth; the colour target ends in TRANSFER_SRC for the readback. */
static void create_main_render_pass(App *app, Pass *pass)
{
    VkAttachmentDescription attachments[2] = {
        {
            .format = COLOR_FORMAT,
            .samples = VK_SAMPLE_COUNT_1_BIT,
            .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
            .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
            .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
            .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
            .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
            .finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
        },
        /* The main depth buffer is not read afterwards. */
        depth_attachment(VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL),
    };
    VkAttachmentReference color_ref = {0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depth_ref = {1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass = {
        .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
        .colorAttachmentCount = 1,
        .pColorAttachments = &color_ref,
        .pDepthStencilAttachment = &depth_ref,
    };
    VkSubpassDependency deps[2] = {
        /* Previous frame's attachment writes and readback copy must finish
         * before this frame clears the attachments again. */
        {
            .srcSubpass = VK_SUBPASS_EXTERNAL,
            .dstSubpass = 0,
            .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | FRAGMENT_TESTS |
                            VK_PIPELINE_STAGE_TRANSFER_BIT,
            .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | FRAGMENT_TESTS,
            .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
            .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        },
        /* Makes the colour result available to the readback copy. */
        {
            .srcSubpass = 0,
            .dstSubpass = VK_SUBPASS_EXTERNAL,
            .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
            .dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT,
            .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
            .dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT,
        },
    };
    create_render_pass(app, pass, attachments, 2, &subpass, deps);
}

/* Depth only; the shadow map ends in SHADER_READ_ONLY for the main pass. */
static void create_shadow_render_pass(App *app, Pass *pass)
{
    VkAttachmentDescription attachment =
        depth_attachment(VK_ATTACHMENT_STORE_OP_STORE, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    VkAttachmentReference depth_ref = {0, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass = {
        .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
        .pDepthStencilAttachment = &depth_ref,
    };
    VkSubpassDependency deps[2] = {
        /* The previous frame's main pass sampled the shadow map: wait for
         * those reads before clearing it. */
        {
            .srcSubpass = VK_SUBPASS_EXTERNAL,
            .dstSubpass = 0,
            .srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
            .dstStageMask = FRAGMENT_TESTS,
            .srcAccessMask = 0,
            .dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        },
        /* Depth writes become visible to the main pass's fragment shader;
         * the layout change to SHADER_READ_ONLY happens inside this scope. */
        {
            .srcSubpass = 0,
            .dstSubpass = VK_SUBPASS_EXTERNAL,
            .srcStageMask = FRAGMENT_TESTS,
            .dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
            .srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
            .dstAccessMask = VK_ACCESS_SHADER_READ_BIT,
        },
    };
    create_render_pass(app, pass, &attachment, 1, &subpass, deps);
}

static void create_framebuffer(App *app, Pass *pass, const VkImageView *views, uint32_t count)
{
    VkFramebufferCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
        .renderPass = pass->render_pass,
        .attachmentCount = count,
        .pAttachments = views,
        .width = pass->width,
        .height = pass->height,
        .layers = 1,
    };
    VK_CHECK(app, vkCreateFramebuffer(app->vk.device, &info, NULL, &pass->framebuffer));
}

static void create_set_layout(App *app, Pass *pass, const VkDescriptorSetLayoutBinding *bindings, uint32_t n)
{
    if (n > 0) {
        VkDescriptorSetLayoutCreateInfo info = {
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
            .bindingCount = n,
            .pBindings = bindings,
        };
        VK_CHECK(app, vkCreateDescriptorSetLayout(app->vk.device, &info, NULL, &pass->set_layout));
    }
    VkPipelineLayoutCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
        .setLayoutCount = n > 0 ? 1 : 0,
        .pSetLayouts = n > 0 ? &pass->set_layout : NULL,
    };
    VK_CHECK(app, vkCreatePipelineLayout(app->vk.device, &info, NULL, &pass->pipeline_layout));
}

/* Every fixed-function state of a pipeline, kept together because the
 * create infos point at each other. */
typedef struct {
    VkVertexInputAttributeDescription attrs[VERTEX_ATTRIBUTES];
    VkVertexInputBindingDescription binding;
    VkPipelineVertexInputStateCreateInfo vertex_input;
    VkPipelineInputAssemblyStateCreateInfo assembly;
    VkViewport viewport;
    VkRect2D scissor;
    VkPipelineViewportStateCreateInfo viewport_state;
    VkPipelineRasterizationStateCreateInfo raster;
    VkPipelineMultisampleStateCreateInfo multisample;
    VkPipelineDepthStencilStateCreateInfo depth;
    VkPipelineColorBlendAttachmentState blend_attachment;
    VkPipelineColorBlendStateCreateInfo blend;
} PipelineState;

static void init_vertex_input(PipelineState *st, const Shader *vert)
{
    static const VkFormat formats[VERTEX_ATTRIBUTES] = VERTEX_ATTRIBUTE_FORMATS;
    static const uint32_t offsets[VERTEX_ATTRIBUTES] = VERTEX_ATTRIBUTE_OFFSETS;
    uint32_t attr_count = 0;
    /* Only what the shader consumes, so that partial shaders validate cleanly. */
    for (uint32_t loc = 0; loc < VERTEX_ATTRIBUTES; loc++)
        if (vert->input_locations & (1u << loc))
            st->attrs[attr_count++] = (VkVertexInputAttributeDescription){loc, 0, formats[loc], offsets[loc]};
    st->binding = (VkVertexInputBindingDescription){0, VERTEX_STRIDE, VK_VERTEX_INPUT_RATE_VERTEX};
    st->vertex_input = (VkPipelineVertexInputStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = attr_count ? 1 : 0,
        .pVertexBindingDescriptions = &st->binding,
        .vertexAttributeDescriptionCount = attr_count,
        .pVertexAttributeDescriptions = st->attrs,
    };
    st->assembly = (VkPipelineInputAssemblyStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
    };
}

static void init_raster_state(PipelineState *st, const Pass *pass)
{
    /* Positive height: Vulkan's y-down convention; the caller's projection
     * matrix does the flip. */
    st->viewport = (VkViewport){0, 0, (float)pass->width, (float)pass->height, 0.0f, 1.0f};
    st->scissor = (VkRect2D){{0, 0}, {pass->width, pass->height}};
    st->viewport_state = (VkPipelineViewportStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
        .viewportCount = 1,
        .pViewports = &st->viewport,
        .scissorCount = 1,
        .pScissors = &st->scissor,
    };
    st->raster = (VkPipelineRasterizationStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL,
        .cullMode = VK_CULL_MODE_NONE,
        .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .lineWidth = 1.0f,
    };
    st->multisample = (VkPipelineMultisampleStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT,
    };
}

static void init_output_state(PipelineState *st)
{
    st->depth = (VkPipelineDepthStencilStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = VK_TRUE,
        .depthWriteEnable = VK_TRUE,
        .depthCompareOp = VK_COMPARE_OP_LESS,
    };
    st->blend_attachment = (VkPipelineColorBlendAttachmentState){
        .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                          VK_COLOR_COMPONENT_A_BIT,
    };
    st->blend = (VkPipelineColorBlendStateCreateInfo){
        .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
        .attachmentCount = 1,
        .pAttachments = &st->blend_attachment,
    };
}

/* frag NULL: a depth-only pipeline (the shadow pass). */
static void create_pipeline(App *app, Pass *pass, const Shader *vert, const Shader *frag)
{
    PipelineState st;
    init_vertex_input(&st, vert);
    init_raster_state(&st, pass);
    init_output_state(&st);
    VkPipelineShaderStageCreateInfo stages[2] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = pass->vert,
         .pName = vert->entry},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = pass->frag,
         .pName = frag ? frag->entry : NULL},
    };
    VkGraphicsPipelineCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
        .stageCount = frag ? 2 : 1,
        .pStages = stages,
        .pVertexInputState = &st.vertex_input,
        .pInputAssemblyState = &st.assembly,
        .pViewportState = &st.viewport_state,
        .pRasterizationState = &st.raster,
        .pMultisampleState = &st.multisample,
        .pDepthStencilState = &st.depth,
        .pColorBlendState = frag ? &st.blend : NULL, /* depth-only pass has no colour attachment */
        .layout = pass->pipeline_layout,
        .renderPass = pass->render_pass,
        .subpass = 0,
    };
    VK_CHECK(app, vkCreateGraphicsPipelines(app->vk.device, VK_NULL_HANDLE, 1, &info, NULL, &pass->pipeline));
}

/* ---------------------------------------------------------- descriptors */

static VkDescriptorType descriptor_type(DescKind kind)
{
    return kind == DESC_UNIFORM ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

/* Descriptor counts by type, for sizing the pool. */
typedef struct {
    uint32_t uniforms, samplers;
} DescriptorCounts;

/* The main pass's set layout, and the shadow pass's (empty if the shadow
 * vertex shader declares no uniform block). */
static DescriptorCounts create_set_layouts(App *app)
{
    Offscreen *off = &app->off;
    const Inputs *in = &app->in;
    VkDescriptorSetLayoutBinding bindings[MAX_BINDINGS];
    DescriptorCounts counts = {0, 0};
    for (uint32_t i = 0; i < in->binding_count; i++) {
        const ResolvedBinding *b = &in->bindings[i];
        int uniform = b->kind == DESC_UNIFORM;
        counts.uniforms += uniform;
        counts.samplers += !uniform;
        bindings[i] = (VkDescriptorSetLayoutBinding){
            .binding = b->binding,
            .descriptorType = descriptor_type(b->kind),
            .descriptorCount = 1,
            .stageFlags = (b->in_vertex ? VK_SHADER_STAGE_VERTEX_BIT : 0) |
                          (b->in_fragment ? VK_SHADER_STAGE_FRAGMENT_BIT : 0),
        };
    }
    create_set_layout(app, &off->main, bindings, in->binding_count);

    if (in->have_shadow) {
        int shadow_ubo = in->shadow_uniforms.data != NULL;
        VkDescriptorSetLayoutBinding b = {SHADOW_UNIFORMS_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                          VK_SHADER_STAGE_VERTEX_BIT, NULL};
        create_set_layout(app, &off->shadow_pass, &b, shadow_ubo ? 1 : 0);
        counts.uniforms += shadow_ubo;
    }
    return counts;
}

/* One pool for both passes; a set for each pass that has a layout. */
static void allocate_sets(App *app, DescriptorCounts counts)
{
    Offscreen *off = &app->off;
    VkDevice dev = app->vk.device;
    VkDescriptorPoolSize sizes[2];
    uint32_t size_count = 0;
    if (counts.uniforms)
        sizes[size_count++] = (VkDescriptorPoolSize){VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, counts.uniforms};
    if (counts.samplers)
        sizes[size_count++] = (VkDescriptorPoolSize){VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, counts.samplers};
    VkDescriptorPoolCreateInfo pool_info = {
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
        .maxSets = 2,
        .poolSizeCount = size_count,
        .pPoolSizes = sizes,
    };
    VK_CHECK(app, vkCreateDescriptorPool(dev, &pool_info, NULL, &off->descriptor_pool));

    Pass *passes[2] = {&off->main, &off->shadow_pass};
    for (int p = 0; p < 2; p++) {
        if (!passes[p]->set_layout)
            continue;
        VkDescriptorSetAllocateInfo alloc = {
            .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
            .descriptorPool = off->descriptor_pool,
            .descriptorSetCount = 1,
            .pSetLayouts = &passes[p]->set_layout,
        };
        VK_CHECK(app, vkAllocateDescriptorSets(dev, &alloc, &passes[p]->set));
    }
}

/* Points every descriptor at its buffer or image. */
static void write_descriptors(App *app)
{
    Offscreen *off = &app->off;
    const Inputs *in = &app->in;
    VkWriteDescriptorSet writes[MAX_BINDINGS + 1];
    VkDescriptorBufferInfo buffer_infos[MAX_BINDINGS + 1];
    VkDescriptorImageInfo image_infos[MAX_BINDINGS];
    uint32_t w = 0;
    for (uint32_t i = 0; i < in->binding_count; i++) {
        const ResolvedBinding *b = &in->bindings[i];
        writes[w] = (VkWriteDescriptorSet){
            .sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
            .dstSet = off->main.set,
            .dstBinding = b->binding,
            .descriptorCount = 1,
            .descriptorType = descriptor_type(b->kind),
        };
        if (b->kind == DESC_UNIFORM) {
            Buffer *ubo = b->source == SRC_VS_UNIFORMS ? &off->vs_ubo : &off->fs_ubo;
            buffer_infos[w] = (VkDescriptorBufferInfo){ubo->buffer, 0, ubo->size};
            writes[w].pBufferInfo = &buffer_infos[w];
        } else {
            /* The shadow map is in SHADER_READ_ONLY by the time the main
             * pass samples it: the shadow render pass's finalLayout. */
            const Image *img = b->source == SRC_SHADOW ? &off->shadow : &off->textures[b->texture];
            image_infos[w] = (VkDescriptorImageInfo){img->sampler, img->view,
                                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            writes[w].pImageInfo = &image_infos[w];
        }
        w++;
    }
    if (in->have_shadow && in->shadow_uniforms.data) {
        buffer_infos[w] = (VkDescriptorBufferInfo){off->shadow_ubo.buffer, 0, off->shadow_ubo.size};
        writes[w] = (VkWriteDescriptorSet){
            .sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
            .dstSet = off->shadow_pass.set,
            .dstBinding = SHADOW_UNIFORMS_BINDING,
            .descriptorCount = 1,
            .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
            .pBufferInfo = &buffer_infos[w],
        };
        w++;
    }
    vkUpdateDescriptorSets(app->vk.device, w, writes, 0, NULL);
}

static void create_descriptors(App *app)
{
    DescriptorCounts counts = create_set_layouts(app);
    if (counts.uniforms + counts.samplers == 0)
        return;
    allocate_sets(app, counts);
    write_descriptors(app);
}

/* ------------------------------------------------------- frame commands */

static void record_pass(VkCommandBuffer cmd, const Offscreen *off, const Pass *pass, const VkClearValue *clears,
                        uint32_t clear_count, uint32_t index_count)
{
    VkRenderPassBeginInfo begin = {
        .sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
        .renderPass = pass->render_pass,
        .framebuffer = pass->framebuffer,
        .renderArea = {{0, 0}, {pass->width, pass->height}},
        .clearValueCount = clear_count,
        .pClearValues = clears,
    };
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass->pipeline);
    if (pass->set)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass->pipeline_layout, DESCRIPTOR_SET, 1,
                                &pass->set, 0, NULL);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &off->vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, off->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, index_count, 1, 0, 0, 0);
    vkCmdEndRenderPass(cmd);
}

static void record_frame(App *app)
{
    Offscreen *off = &app->off;
    VkCommandBufferAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = app->vk.command_pool,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VK_CHECK(app, vkAllocateCommandBuffers(app->vk.device, &alloc, &off->frame_cmd));
    /* Recorded once, submitted every frame: frames differ only in timing. */
    VkCommandBufferBeginInfo begin = {.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VkCommandBuffer cmd = off->frame_cmd;
    VK_CHECK(app, vkBeginCommandBuffer(cmd, &begin));
    if (off->query_pool) {
        vkCmdResetQueryPool(cmd, off->query_pool, 0, 2);
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, off->query_pool, 0);
    }
    uint32_t index_count = app->in.mesh.index_count;
    if (app->in.have_shadow) {
        VkClearValue clear = {.depthStencil = {1.0f, 0}};
        record_pass(cmd, off, &off->shadow_pass, &clear, 1, index_count);
    }
    VkClearValue clears[2];
    memcpy(clears[0].color.float32, app->opt.clear, sizeof app->opt.clear);
    clears[1].depthStencil = (VkClearDepthStencilValue){1.0f, 0};
    record_pass(cmd, off, &off->main, clears, 2, index_count);
    if (off->query_pool)
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, off->query_pool, 1);
    VK_CHECK(app, vkEndCommandBuffer(cmd));
}

/* ------------------------------------------------------------- public */

static void require_formats(App *app)
{
    require_format(app, COLOR_FORMAT, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                   "the R32G32B32A32_SFLOAT colour target");
    require_format(app, DEPTH_FORMAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, "the D32_SFLOAT depth buffer");
    if (app->in.texture_count)
        require_format(app, COLOR_FORMAT,
                       VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                           VK_FORMAT_FEATURE_TRANSFER_DST_BIT,
                       "linearly filtered R32G32B32A32_SFLOAT textures");
    if (app->in.have_shadow)
        require_format(app, DEPTH_FORMAT,
                       VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT,
                       "a sampled D32_SFLOAT shadow map");
}

static void upload_inputs(App *app)
{
    Offscreen *off = &app->off;
    const Inputs *in = &app->in;
    const Mesh *mesh = &in->mesh;
    upload_buffer(app, &off->vertices, mesh->vertices, (size_t)mesh->vertex_count * VERTEX_STRIDE,
                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    upload_buffer(app, &off->indices, mesh->indices, (size_t)mesh->index_count * INDEX_BYTES,
                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (in->vs_uniforms.data)
        upload_buffer(app, &off->vs_ubo, in->vs_uniforms.data, in->vs_uniforms.size,
                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (in->fs_uniforms.data)
        upload_buffer(app, &off->fs_ubo, in->fs_uniforms.data, in->fs_uniforms.size,
                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (in->shadow_uniforms.data)
        upload_buffer(app, &off->shadow_ubo, in->shadow_uniforms.data, in->shadow_uniforms.size,
                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    for (uint32_t i = 0; i < in->texture_count; i++)
        upload_texture(app, &in->textures[i], &off->textures[i]);
}

/* Colour and depth targets, and the shadow map when there is a pre-pass. */
static void create_targets(App *app)
{
    Offscreen *off = &app->off;
    const Options *o = &app->opt;
    image_create(app, &off->color, COLOR_FORMAT, o->width, o->height, 1,
                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT, 0);
    image_create(app, &off->depth, DEPTH_FORMAT, o->width, o->height, 1, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                 VK_IMAGE_ASPECT_DEPTH_BIT, 0);
    if (app->in.have_shadow) {
        image_create(app, &off->shadow, DEPTH_FORMAT, o->shadow_size, o->shadow_size, 1,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                     VK_IMAGE_ASPECT_DEPTH_BIT, 0);
        /* Depth values are compared in the shader, never blended. */
        sampler_create(app, &off->shadow, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    }
}

static void create_passes(App *app)
{
    Offscreen *off = &app->off;
    const Inputs *in = &app->in;
    off->main.width = app->opt.width;
    off->main.height = app->opt.height;
    off->main.vert = shader_module(app, &in->vert);
    off->main.frag = shader_module(app, &in->frag);
    create_main_render_pass(app, &off->main);
    VkImageView views[2] = {off->color.view, off->depth.view};
    create_framebuffer(app, &off->main, views, 2);
    create_pipeline(app, &off->main, &in->vert, &in->frag);

    if (in->have_shadow) {
        Pass *sp = &off->shadow_pass;
        sp->width = sp->height = app->opt.shadow_size;
        sp->vert = shader_module(app, &in->shadow_vert);
        create_shadow_render_pass(app, sp);
        create_framebuffer(app, sp, &off->shadow.view, 1);
        create_pipeline(app, sp, &in->shadow_vert, NULL);
    }
}

/* Timestamp queries (when the queue has them), the frame fence, the
 * recorded frame and room for the per-frame timings. */
static void create_frame_state(App *app)
{
    Offscreen *off = &app->off;
    VkDevice dev = app->vk.device;
    if (app->vk.timestamp_valid_bits > 0) {
        VkQueryPoolCreateInfo info = {
            .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
            .queryType = VK_QUERY_TYPE_TIMESTAMP,
            .queryCount = 2,
        };
        VK_CHECK(app, vkCreateQueryPool(dev, &info, NULL, &off->query_pool));
    }
    VkFenceCreateInfo fence_info = {.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(app, vkCreateFence(dev, &fence_info, NULL, &off->fence));
    record_frame(app);

    off->cpu_ms = calloc(app->opt.frames, sizeof *off->cpu_ms);
    off->gpu_ms = calloc(app->opt.frames, sizeof *off->gpu_ms);
    if (!off->cpu_ms || !off->gpu_ms)
        app_fail(app, EXIT_VULKAN, "out of memory for %u frame timings", app->opt.frames);
}

void offscreen_create(App *app)
{
    check_limits(app);
    require_formats(app);
    upload_inputs(app);
    create_targets(app);
    create_descriptors(app);
    create_passes(app);
    create_frame_state(app);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

void offscreen_run_frames(App *app)
{
    Offscreen *off = &app->off;
    VkDevice dev = app->vk.device;
    uint32_t bits = app->vk.timestamp_valid_bits;
    uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    double period_ns = app->vk.props.limits.timestampPeriod;
    VkSubmitInfo submit = {
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
        .commandBufferCount = 1,
        .pCommandBuffers = &off->frame_cmd,
    };
    for (uint32_t f = 0; f < app->opt.frames; f++) {
        double t0 = now_ms();
        VK_CHECK(app, vkQueueSubmit(app->vk.queue, 1, &submit, off->fence));
        VK_CHECK(app, vkWaitForFences(dev, 1, &off->fence, VK_TRUE, UINT64_MAX));
        double t1 = now_ms();
        VK_CHECK(app, vkResetFences(dev, 1, &off->fence));
        off->cpu_ms[f] = t1 - t0;
        off->gpu_ms[f] = -1.0;
        if (off->query_pool) {
            uint64_t ts[2];
            VK_CHECK(app, vkGetQueryPoolResults(dev, off->query_pool, 0, 2, sizeof ts, ts, sizeof ts[0],
                                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
            uint64_t ticks = ((ts[1] & mask) - (ts[0] & mask)) & mask; /* wrap-safe within validBits */
            off->gpu_ms[f] = (double)ticks * period_ns / 1e6;
        }
        off->frames_done = f + 1;
    }
}

void offscreen_destroy(App *app)
{
    Offscreen *off = &app->off;
    VkDevice dev = app->vk.device;
    if (dev) {
        vkDeviceWaitIdle(dev);
        Pass *passes[2] = {&off->main, &off->shadow_pass};
        for (int p = 0; p < 2; p++) {
            Pass *pass = passes[p];
            if (pass->pipeline) vkDestroyPipeline(dev, pass->pipeline, NULL);
            if (pass->pipeline_layout) vkDestroyPipelineLayout(dev, pass->pipeline_layout, NULL);
            if (pass->set_layout) vkDestroyDescriptorSetLayout(dev, pass->set_layout, NULL);
            if (pass->framebuffer) vkDestroyFramebuffer(dev, pass->framebuffer, NULL);
            if (pass->render_pass) vkDestroyRenderPass(dev, pass->render_pass, NULL);
            if (pass->vert) vkDestroyShaderModule(dev, pass->vert, NULL);
            if (pass->frag) vkDestroyShaderModule(dev, pass->frag, NULL);
        }
        if (off->descriptor_pool) vkDestroyDescriptorPool(dev, off->descriptor_pool, NULL);
        if (off->query_pool) vkDestroyQueryPool(dev, off->query_pool, NULL);
        if (off->fence) vkDestroyFence(dev, off->fence, NULL);
        if (off->frame_cmd) vkFreeCommandBuffers(dev, app->vk.command_pool, 1, &off->frame_cmd);
        Buffer *buffers[] = {&off->vertices, &off->indices, &off->vs_ubo, &off->fs_ubo, &off->shadow_ubo,
                             &off->readback};
        for (size_t i = 0; i < sizeof buffers / sizeof buffers[0]; i++)
            buffer_destroy(dev, buffers[i]);
        for (uint32_t i = 0; i < MAX_TEXTURES; i++)
            image_destroy(dev, &off->textures[i]);
        image_destroy(dev, &off->color);
        image_destroy(dev, &off->depth);
        image_destroy(dev, &off->shadow);
    }
    free(off->cpu_ms);
    free(off->gpu_ms);
    memset(off, 0, sizeof *off);
}
