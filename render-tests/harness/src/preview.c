/* The only file that includes GLFW. The offscreen pass is rendered exactly
 * as headless; each frame its colour target is blitted onto the swapchain
 * image, so what the window shows is what --out would contain. */
#include "preview.h"

#include "app.h"
#include "readback.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SWAPCHAIN_IMAGES 8

typedef struct Preview {
    GLFWwindow *window;
    VkSwapchainKHR swapchain;
    VkFormat format;
    VkExtent2D extent;
    uint32_t image_count;
    VkImage images[MAX_SWAPCHAIN_IMAGES];
    VkCommandBuffer blit[MAX_SWAPCHAIN_IMAGES];
    VkSemaphore rendered[MAX_SWAPCHAIN_IMAGES]; /* per image: present may still hold the last one */
    VkSemaphore acquired;
    VkFence fence;
    int can_capture;         /* the swapchain images can be a copy's source */
    Buffer capture;          /* --control's capture: the presented image's bytes */
    VkCommandBuffer capture_cmd;
    double cursor_x, cursor_y; /* where the last orbit event left the cursor */
    int dragging;
} Preview;

static void create_surface(App *app)
{
    VK_CHECK(app, glfwCreateWindowSurface(app->vk.instance, app->preview->window, NULL, &app->vk.surface));
}

void preview_prepare(App *app)
{
    if (!glfwInit())
        app_fail(app, EXIT_MISSING, "--window: cannot initialise GLFW (no display?)");
    if (!glfwVulkanSupported())
        app_fail(app, EXIT_MISSING, "--window: GLFW found no Vulkan loader");
    app->preview = calloc(1, sizeof *app->preview);
    if (!app->preview)
        app_fail(app, EXIT_VULKAN, "out of memory");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    app->preview->window = glfwCreateWindow((int)app->opt.width, (int)app->opt.height, "weaver-render", NULL, NULL);
    if (!app->preview->window)
        app_fail(app, EXIT_MISSING, "--window: cannot create a window");
    uint32_t n = 0;
    const char **names = glfwGetRequiredInstanceExtensions(&n);
    if (!names || n > 15)
        app_fail(app, EXIT_MISSING, "--window: no usable Vulkan surface extensions");
    for (uint32_t i = 0; i < n; i++)
        app->vk.instance_extensions[app->vk.instance_extension_count++] = names[i];
    app->vk.want_swapchain = 1;
    app->vk.create_surface = create_surface;
}

static void destroy_swapchain_objects(App *app)
{
    Preview *p = app->preview;
    VkDevice dev = app->vk.device;
    for (uint32_t i = 0; i < MAX_SWAPCHAIN_IMAGES; i++) {
        if (p->blit[i])
            vkFreeCommandBuffers(dev, app->vk.command_pool, 1, &p->blit[i]);
        p->blit[i] = VK_NULL_HANDLE;
    }
    if (p->capture_cmd)
        vkFreeCommandBuffers(dev, app->vk.command_pool, 1, &p->capture_cmd);
    p->capture_cmd = VK_NULL_HANDLE;
    if (p->swapchain)
        vkDestroySwapchainKHR(dev, p->swapchain, NULL);
    p->swapchain = VK_NULL_HANDLE;
}

static VkImageMemoryBarrier image_barrier(VkImage image, VkAccessFlags src, VkAccessFlags dst, VkImageLayout from,
                                          VkImageLayout to)
{
    VkImageMemoryBarrier b = {
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER,
        .srcAccessMask = src,
        .dstAccessMask = dst,
        .oldLayout = from,
        .newLayout = to,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = image,
        .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1},
    };
    return b;
}

static void barrier(VkCommandBuffer cmd, VkPipelineStageFlags from, VkPipelineStageFlags to,
                    VkImageMemoryBarrier b)
{
    vkCmdPipelineBarrier(cmd, from, to, 0, 0, NULL, 0, NULL, 1, &b);
}

/* The presented image, still in TRANSFER_DST, copied into p->capture. */
static void record_capture_copy(App *app, VkCommandBuffer cmd, VkImage image)
{
    Preview *p = app->preview;
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            image_barrier(image, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL));
    VkBufferImageCopy region = {
        .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .imageExtent = {p->extent.width, p->extent.height, 1},
    };
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p->capture.buffer, 1, &region);
    VkBufferMemoryBarrier to_host = {
        .sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = VK_ACCESS_HOST_READ_BIT,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .buffer = p->capture.buffer,
        .size = VK_WHOLE_SIZE,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, NULL, 1, &to_host, 0,
                         NULL);
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            image_barrier(image, VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
}

/* Blits the colour target onto swapchain image i and readies it for
 * presenting; with `capture`, also copies the result into p->capture. */
static VkCommandBuffer record_blit(App *app, uint32_t i, int capture)
{
    Preview *p = app->preview;
    VkCommandBufferAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = app->vk.command_pool,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VkCommandBuffer cmd;
    VK_CHECK(app, vkAllocateCommandBuffers(app->vk.device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin = {.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(app, vkBeginCommandBuffer(cmd, &begin));
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            image_barrier(p->images[i], 0, VK_ACCESS_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
    VkImageBlit region = {
        .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .srcOffsets = {{0, 0, 0}, {(int32_t)app->opt.width, (int32_t)app->opt.height, 1}},
        .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .dstOffsets = {{0, 0, 0}, {(int32_t)p->extent.width, (int32_t)p->extent.height, 1}},
    };
    /* The colour target is already TRANSFER_SRC: the render pass's finalLayout. */
    vkCmdBlitImage(cmd, app->off.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p->images[i],
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    if (capture)
        record_capture_copy(app, cmd, p->images[i]);
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT,
            image_barrier(p->images[i], VK_ACCESS_TRANSFER_WRITE_BIT, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          VK_IMAGE_LAYOUT_PRESENT_SRC_KHR));
    VK_CHECK(app, vkEndCommandBuffer(cmd));
    return cmd;
}

static void record_blits(App *app)
{
    Preview *p = app->preview;
    for (uint32_t i = 0; i < p->image_count; i++) {
        if (p->blit[i])
            vkFreeCommandBuffers(app->vk.device, app->vk.command_pool, 1, &p->blit[i]);
        p->blit[i] = record_blit(app, i, 0);
    }
}

static int is_srgb(VkFormat f)
{
    return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_A8B8G8R8_SRGB_PACK32;
}

/* The first surface format the device can blit into, sRGB ones first; the colour target
 * must be able to be the blit's source. */
static VkSurfaceFormatKHR choose_surface_format(App *app)
{
    VkPhysicalDevice pd = app->vk.physical;
    VkSurfaceKHR surface = app->vk.surface;
    uint32_t nf = 0;
    VK_CHECK(app, vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &nf, NULL));
    VkSurfaceFormatKHR formats[64];
    if (nf == 0)
        app_fail(app, EXIT_MISSING, "--window: surface has no formats");
    if (nf > 64)
        nf = 64;
    VkResult r = vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &nf, formats);
    if (r != VK_SUCCESS && r != VK_INCOMPLETE)
        vk_fail(app, __FILE__, __LINE__, "vkGetPhysicalDeviceSurfaceFormatsKHR", r);
    VkSurfaceFormatKHR chosen = {VK_FORMAT_UNDEFINED, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
    /* An sRGB format first: the blit then encodes the linear colour as the PNGs of render do. */
    for (int want_srgb = 1; want_srgb >= 0 && chosen.format == VK_FORMAT_UNDEFINED; want_srgb--) {
        for (uint32_t i = 0; i < nf && chosen.format == VK_FORMAT_UNDEFINED; i++) {
            VkFormatProperties fp;
            vkGetPhysicalDeviceFormatProperties(pd, formats[i].format, &fp);
            if ((fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) && is_srgb(formats[i].format) == want_srgb)
                chosen = formats[i];
        }
    }
    if (chosen.format == VK_FORMAT_UNDEFINED)
        app_fail(app, EXIT_MISSING, "--window: no surface format can be a blit destination");
    VkFormatProperties src;
    vkGetPhysicalDeviceFormatProperties(pd, VK_FORMAT_R32G32B32A32_SFLOAT, &src);
    if (!(src.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
        app_fail(app, EXIT_MISSING, "--window: R32G32B32A32_SFLOAT cannot be a blit source on this device");
    return chosen;
}

static VkExtent2D swapchain_extent(const Preview *p, const VkSurfaceCapabilitiesKHR *caps)
{
    VkExtent2D extent = caps->currentExtent;
    if (extent.width == UINT32_MAX) {
        int w, h;
        glfwGetFramebufferSize(p->window, &w, &h);
        extent.width = (uint32_t)(w > 0 ? w : 1);
        extent.height = (uint32_t)(h > 0 ? h : 1);
    }
    return extent;
}

static void create_swapchain(App *app)
{
    Preview *p = app->preview;
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(app, vkGetPhysicalDeviceSurfaceCapabilitiesKHR(app->vk.physical, app->vk.surface, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        app_fail(app, EXIT_MISSING, "--window: swapchain images cannot be blit targets");
    VkSurfaceFormatKHR chosen = choose_surface_format(app);
    p->format = chosen.format;
    p->can_capture = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    p->extent = swapchain_extent(p, &caps);
    uint32_t count = caps.minImageCount + 1;
    if (caps.maxImageCount && count > caps.maxImageCount)
        count = caps.maxImageCount;
    VkSwapchainCreateInfoKHR info = {
        .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
        .surface = app->vk.surface,
        .minImageCount = count,
        .imageFormat = chosen.format,
        .imageColorSpace = chosen.colorSpace,
        .imageExtent = p->extent,
        .imageArrayLayers = 1,
        .imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | (p->can_capture ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0),
        .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
        .preTransform = caps.currentTransform,
        .compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : (VkCompositeAlphaFlagBitsKHR)(caps.supportedCompositeAlpha &
                                                              -caps.supportedCompositeAlpha),
        .presentMode = VK_PRESENT_MODE_FIFO_KHR, /* the only mode every driver must offer */
        .clipped = VK_TRUE,
    };
    VK_CHECK(app, vkCreateSwapchainKHR(app->vk.device, &info, NULL, &p->swapchain));
    VK_CHECK(app, vkGetSwapchainImagesKHR(app->vk.device, p->swapchain, &p->image_count, NULL));
    if (p->image_count > MAX_SWAPCHAIN_IMAGES)
        app_fail(app, EXIT_VULKAN, "--window: %u swapchain images, at most %d supported", p->image_count,
                 MAX_SWAPCHAIN_IMAGES);
    VK_CHECK(app, vkGetSwapchainImagesKHR(app->vk.device, p->swapchain, &p->image_count, p->images));
    record_blits(app);
}

static void recreate_swapchain(App *app)
{
    VK_CHECK(app, vkDeviceWaitIdle(app->vk.device));
    destroy_swapchain_objects(app);
    create_swapchain(app);
}

static void create_sync_objects(App *app)
{
    Preview *p = app->preview;
    VkDevice dev = app->vk.device;
    VkSemaphoreCreateInfo si = {.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(app, vkCreateSemaphore(dev, &si, NULL, &p->acquired));
    for (uint32_t i = 0; i < MAX_SWAPCHAIN_IMAGES; i++)
        VK_CHECK(app, vkCreateSemaphore(dev, &si, NULL, &p->rendered[i]));
    VkFenceCreateInfo fi = {.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(app, vkCreateFence(dev, &fi, NULL, &p->fence));
}

/* Renders the offscreen frame, runs `blit` (onto swapchain image `index`)
 * and presents it; returns vkQueuePresentKHR's result. */
static VkResult render_and_present(App *app, uint32_t index, VkCommandBuffer blit)
{
    Preview *p = app->preview;
    VkDevice dev = app->vk.device;
    VkCommandBuffer cmds[2] = {app->off.frame_cmd, blit};
    VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSubmitInfo submit = {
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
        .waitSemaphoreCount = 1,
        .pWaitSemaphores = &p->acquired,
        .pWaitDstStageMask = &wait_stage,
        .commandBufferCount = 2,
        .pCommandBuffers = cmds,
        .signalSemaphoreCount = 1,
        .pSignalSemaphores = &p->rendered[index],
    };
    VK_CHECK(app, vkQueueSubmit(app->vk.queue, 1, &submit, p->fence));
    VkPresentInfoKHR present = {
        .sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
        .waitSemaphoreCount = 1,
        .pWaitSemaphores = &p->rendered[index],
        .swapchainCount = 1,
        .pSwapchains = &p->swapchain,
        .pImageIndices = &index,
    };
    VkResult r = vkQueuePresentKHR(app->vk.queue, &present);
    /* One frame in flight keeps the shared frame command buffer and the
     * acquire semaphore safe to reuse. */
    VK_CHECK(app, vkWaitForFences(dev, 1, &p->fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(app, vkResetFences(dev, 1, &p->fence));
    app->off.frames_done++;
    return r;
}

/* A command buffer for this one frame that also copies the presented image
 * into p->capture (created on first use). */
static VkCommandBuffer capture_blit(App *app, uint32_t index)
{
    Preview *p = app->preview;
    if (!p->can_capture)
        app_fail(app, EXIT_MISSING, "--control: the swapchain images cannot be read back on this device");
    VkDeviceSize bytes = (VkDeviceSize)p->extent.width * p->extent.height * 4;
    if (p->capture.buffer && p->capture.size < bytes)
        app_fail(app, EXIT_VULKAN, "--control: the window grew after its first capture");
    if (!p->capture.buffer)
        buffer_create(app, &p->capture, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    if (p->capture_cmd)
        vkFreeCommandBuffers(app->vk.device, app->vk.command_pool, 1, &p->capture_cmd);
    p->capture_cmd = record_blit(app, index, 1);
    return p->capture_cmd;
}

/* Acquires, renders and presents one frame (capturing it when asked);
 * returns whether a picture was presented. */
static int draw_frame(App *app, int capture)
{
    Preview *p = app->preview;
    uint32_t index;
    VkResult r = vkAcquireNextImageKHR(app->vk.device, p->swapchain, UINT64_MAX, p->acquired, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        recreate_swapchain(app);
        return 0;
    }
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR)
        vk_fail(app, __FILE__, __LINE__, "vkAcquireNextImageKHR", r);
    r = render_and_present(app, index, capture ? capture_blit(app, index) : p->blit[index]);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
        recreate_swapchain(app);
    else if (r != VK_SUCCESS)
        vk_fail(app, __FILE__, __LINE__, "vkQueuePresentKHR", r);
    return r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR;
}

/* The captured bytes as RGBA floats, each the 8-bit value over 255, written
 * as an image file; then the acknowledgement. */
static void write_capture(App *app)
{
    Preview *p = app->preview;
    int bgra = p->format == VK_FORMAT_B8G8R8A8_SRGB || p->format == VK_FORMAT_B8G8R8A8_UNORM;
    int rgba = p->format == VK_FORMAT_R8G8B8A8_SRGB || p->format == VK_FORMAT_R8G8B8A8_UNORM ||
               p->format == VK_FORMAT_A8B8G8R8_SRGB_PACK32 || p->format == VK_FORMAT_A8B8G8R8_UNORM_PACK32;
    if (!bgra && !rgba)
        app_fail(app, EXIT_MISSING, "--control: cannot capture swapchain format %d (not 8-bit RGBA or BGRA)",
                 (int)p->format);
    size_t count = (size_t)p->extent.width * p->extent.height;
    float *pixels = malloc(count * 4 * sizeof *pixels);
    if (!pixels)
        app_fail(app, EXIT_VULKAN, "out of memory");
    const uint8_t *bytes = p->capture.mapped;
    static const int from_bgra[4] = {2, 1, 0, 3}, from_rgba[4] = {0, 1, 2, 3};
    const int *order = bgra ? from_bgra : from_rgba;
    for (size_t i = 0; i < count; i++)
        for (int c = 0; c < 4; c++)
            pixels[i * 4 + c] = bytes[i * 4 + (size_t)order[c]] / 255.0f;
    write_image(app, app->control.capture, pixels, p->extent.width, p->extent.height);
    free(pixels);
    printf(CONTROL_CAPTURED "%s %s\n", app->control.capture, is_srgb(p->format) ? "srgb" : "linear");
    app->control.capture[0] = 0;
}

/* ------------------------------------------------------------ --control */

static App *app_of(GLFWwindow *window)
{
    return glfwGetWindowUserPointer(window);
}

static void on_cursor(GLFWwindow *window, double x, double y)
{
    Preview *p = app_of(window)->preview;
    if (p->dragging && (x != p->cursor_x || y != p->cursor_y))
        printf(CONTROL_ORBIT "%.1f %.1f\n", x - p->cursor_x, y - p->cursor_y);
    p->cursor_x = x;
    p->cursor_y = y;
}

static void on_button(GLFWwindow *window, int button, int action, int mods)
{
    (void)mods;
    Preview *p = app_of(window)->preview;
    if (button != GLFW_MOUSE_BUTTON_LEFT)
        return;
    p->dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &p->cursor_x, &p->cursor_y);
}

static void on_scroll(GLFWwindow *window, double dx, double dy)
{
    (void)window;
    (void)dx;
    printf(CONTROL_ZOOM "%.2f\n", dy);
}

static void on_key(GLFWwindow *window, int key, int scancode, int action, int mods)
{
    (void)window;
    (void)scancode;
    (void)mods;
    if (action != GLFW_PRESS)
        return;
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
        printf(CONTROL_KEY "%c\n", 'A' + (key - GLFW_KEY_A));
    else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9)
        printf(CONTROL_KEY "%c\n", '0' + (key - GLFW_KEY_0));
    else if (key == GLFW_KEY_SPACE)
        printf(CONTROL_KEY "SPACE\n");
    else if (key == GLFW_KEY_ESCAPE)
        printf(CONTROL_KEY "ESCAPE\n");
}

static void on_refresh(GLFWwindow *window)
{
    app_of(window)->control.redraw = 1; /* exposed: the picture must be drawn again */
}

/* Draws when something changed, then acknowledges a load and a capture. */
static void present_and_report(App *app)
{
    Control *c = &app->control;
    if (!draw_frame(app, c->capture[0] != 0))
        return; /* the swapchain was recreated: draw again next time round */
    c->redraw = 0;
    if (c->capture[0])
        write_capture(app);
    if (c->loaded[0])
        printf(CONTROL_LOADED "%s\n", c->loaded);
    c->loaded[0] = 0;
}

/* Draws only when asked to or exposed, so an idle preview costs no CPU. */
static void control_loop(App *app)
{
    Preview *p = app->preview;
    Control *c = &app->control;
    glfwSetWindowUserPointer(p->window, app);
    glfwSetCursorPosCallback(p->window, on_cursor);
    glfwSetMouseButtonCallback(p->window, on_button);
    glfwSetScrollCallback(p->window, on_scroll);
    glfwSetKeyCallback(p->window, on_key);
    glfwSetWindowRefreshCallback(p->window, on_refresh);
    snprintf(c->loaded, sizeof c->loaded, "command-line");
    c->redraw = 1;
    while (!glfwWindowShouldClose(p->window) && !c->quit) {
        glfwWaitEventsTimeout(0.02);
        control_poll(app);
        if (c->reloaded)
            record_blits(app); /* the colour target is a new image */
        c->reloaded = 0;
        if (c->redraw && !c->quit)
            present_and_report(app);
    }
}

void preview_run(App *app)
{
    Preview *p = app->preview;
    create_sync_objects(app);
    create_swapchain(app);
    if (app->opt.control) {
        control_loop(app);
        return;
    }
    /* At least one frame, so the image written afterwards is a real one. */
    do {
        glfwPollEvents();
        draw_frame(app, 0);
    } while (!glfwWindowShouldClose(p->window) && !(app->opt.frames_given && app->off.frames_done >= app->opt.frames));
}

void preview_destroy_swapchain(App *app)
{
    Preview *p = app->preview;
    VkDevice dev = app->vk.device;
    if (!p || !dev)
        return;
    vkDeviceWaitIdle(dev);
    destroy_swapchain_objects(app);
    for (uint32_t i = 0; i < MAX_SWAPCHAIN_IMAGES; i++)
        if (p->rendered[i])
            vkDestroySemaphore(dev, p->rendered[i], NULL);
    if (p->acquired)
        vkDestroySemaphore(dev, p->acquired, NULL);
    if (p->fence)
        vkDestroyFence(dev, p->fence, NULL);
    if (p->capture.buffer)
        vkDestroyBuffer(dev, p->capture.buffer, NULL);
    if (p->capture.memory)
        vkFreeMemory(dev, p->capture.memory, NULL); /* unmaps it too */
    memset(&p->capture, 0, sizeof p->capture);
    memset(p->rendered, 0, sizeof p->rendered);
    p->acquired = VK_NULL_HANDLE;
    p->fence = VK_NULL_HANDLE;
}

void preview_destroy_window(App *app)
{
    Preview *p = app->preview;
    if (!p)
        return;
    if (p->window)
        glfwDestroyWindow(p->window);
    glfwTerminate();
    free(p);
    app->preview = NULL;
}
