/* The only file that includes GLFW. The offscreen pass is rendered exactly
 * as headless; each frame its colour target is blitted onto the swapchain
 * image, so what the window shows is what --out would contain. */
#include "preview.h"

#include "app.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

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
    if (p->swapchain)
        vkDestroySwapchainKHR(dev, p->swapchain, NULL);
    p->swapchain = VK_NULL_HANDLE;
}

static void record_blit(App *app, uint32_t i)
{
    Preview *p = app->preview;
    VkCommandBufferAllocateInfo alloc = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = app->vk.command_pool,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VK_CHECK(app, vkAllocateCommandBuffers(app->vk.device, &alloc, &p->blit[i]));
    VkCommandBuffer cmd = p->blit[i];
    VkCommandBufferBeginInfo begin = {.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(app, vkBeginCommandBuffer(cmd, &begin));
    VkImageMemoryBarrier to_dst = {
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER,
        .srcAccessMask = 0,
        .dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
        .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
        .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = p->images[i],
        .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1},
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, NULL, 0, NULL, 1,
                         &to_dst);
    VkImageBlit region = {
        .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .srcOffsets = {{0, 0, 0}, {(int32_t)app->opt.width, (int32_t)app->opt.height, 1}},
        .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .dstOffsets = {{0, 0, 0}, {(int32_t)p->extent.width, (int32_t)p->extent.height, 1}},
    };
    /* The colour target is already TRANSFER_SRC: the render pass's finalLayout. */
    vkCmdBlitImage(cmd, app->off.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p->images[i],
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    VkImageMemoryBarrier to_present = to_dst;
    to_present.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_present.dstAccessMask = 0;
    to_present.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_present.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, NULL, 0,
                         NULL, 1, &to_present);
    VK_CHECK(app, vkEndCommandBuffer(cmd));
}

/* The first surface format the device can blit into; the colour target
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
    for (uint32_t i = 0; i < nf && chosen.format == VK_FORMAT_UNDEFINED; i++) {
        VkFormatProperties fp;
        vkGetPhysicalDeviceFormatProperties(pd, formats[i].format, &fp);
        if (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT)
            chosen = formats[i];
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
        .imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT,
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
    for (uint32_t i = 0; i < p->image_count; i++)
        record_blit(app, i);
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

/* Renders the offscreen frame, blits it onto swapchain image `index` and
 * presents it; returns vkQueuePresentKHR's result. */
static VkResult render_and_present(App *app, uint32_t index)
{
    Preview *p = app->preview;
    VkDevice dev = app->vk.device;
    VkCommandBuffer cmds[2] = {app->off.frame_cmd, p->blit[index]};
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

void preview_run(App *app)
{
    Preview *p = app->preview;
    create_sync_objects(app);
    create_swapchain(app);
    /* At least one frame, so the image written afterwards is a real one. */
    do {
        glfwPollEvents();
        uint32_t index;
        VkResult r = vkAcquireNextImageKHR(app->vk.device, p->swapchain, UINT64_MAX, p->acquired, VK_NULL_HANDLE,
                                           &index);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) {
            recreate_swapchain(app);
            continue;
        }
        if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR)
            vk_fail(app, __FILE__, __LINE__, "vkAcquireNextImageKHR", r);
        r = render_and_present(app, index);
        if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
            recreate_swapchain(app);
        else if (r != VK_SUCCESS)
            vk_fail(app, __FILE__, __LINE__, "vkQueuePresentKHR", r);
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
