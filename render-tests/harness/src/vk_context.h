/* Instance, device selection, validation messenger and the VK_CHECK macro. */
#ifndef WEAVER_VK_CONTEXT_H
#define WEAVER_VK_CONTEXT_H

#include <vulkan/vulkan.h>

struct App;

typedef struct {
    VkInstance instance;
    VkDebugUtilsMessengerEXT messenger;
    VkPhysicalDevice physical;
    VkPhysicalDeviceProperties props;
    VkPhysicalDeviceMemoryProperties memory;
    char driver_info[VK_MAX_DRIVER_INFO_SIZE + VK_MAX_DRIVER_NAME_SIZE + 2];
    uint32_t queue_family;
    uint32_t timestamp_valid_bits;
    VkDevice device;
    VkQueue queue;
    VkCommandPool command_pool;
    /* Set by the --window preview before vk_context_create; unused headless. */
    const char *instance_extensions[16];
    uint32_t instance_extension_count;
    int want_swapchain;
    void (*create_surface)(struct App *app); /* called between instance and device */
    VkSurfaceKHR surface;
    unsigned validation_messages; /* survives vk_context_destroy: read at exit */
} VkCtx;

/* Every Vulkan call goes through this: a failure names the call site, the
 * call and the result, then takes the common cleanup path (exit 3). */
#define VK_CHECK(app, call)                                                  \
    do {                                                                     \
        VkResult vk_check_result_ = (call);                                  \
        if (vk_check_result_ != VK_SUCCESS)                                  \
            vk_fail((app), __FILE__, __LINE__, #call, vk_check_result_);     \
    } while (0)

_Noreturn void vk_fail(struct App *app, const char *file, int line, const char *call, VkResult r);
const char *vk_result_name(VkResult r);

/* Creates instance (+ validation), picks the device per --device, creates
 * the logical device, one graphics queue and a command pool. */
void vk_context_create(struct App *app);
void vk_context_destroy(VkCtx *vk);

/* Index of a memory type allowed by type_bits having all of `want`, or -1. */
int vk_find_memory_type(const VkCtx *vk, uint32_t type_bits, VkMemoryPropertyFlags want);

/* "NAME (driver X.Y.Z, api X.Y.Z)" */
void vk_describe_device(const VkCtx *vk, char *out, size_t out_len);

#endif
