#include "app.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VALIDATION_LAYER "VK_LAYER_KHRONOS_validation"

const char *vk_result_name(VkResult r)
{
    switch (r) {
#define NAME(x) case x: return #x;
    NAME(VK_SUCCESS) NAME(VK_NOT_READY) NAME(VK_TIMEOUT) NAME(VK_EVENT_SET) NAME(VK_EVENT_RESET)
    NAME(VK_INCOMPLETE) NAME(VK_ERROR_OUT_OF_HOST_MEMORY) NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    NAME(VK_ERROR_INITIALIZATION_FAILED) NAME(VK_ERROR_DEVICE_LOST) NAME(VK_ERROR_MEMORY_MAP_FAILED)
    NAME(VK_ERROR_LAYER_NOT_PRESENT) NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
    NAME(VK_ERROR_FEATURE_NOT_PRESENT) NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
    NAME(VK_ERROR_TOO_MANY_OBJECTS) NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
    NAME(VK_ERROR_FRAGMENTED_POOL) NAME(VK_ERROR_UNKNOWN) NAME(VK_ERROR_OUT_OF_POOL_MEMORY)
    NAME(VK_ERROR_INVALID_EXTERNAL_HANDLE) NAME(VK_ERROR_FRAGMENTATION)
    NAME(VK_ERROR_SURFACE_LOST_KHR) NAME(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    NAME(VK_SUBOPTIMAL_KHR) NAME(VK_ERROR_OUT_OF_DATE_KHR) NAME(VK_ERROR_VALIDATION_FAILED_EXT)
#undef NAME
    default: return "VK_RESULT_UNKNOWN";
    }
}

_Noreturn void vk_fail(App *app, const char *file, int line, const char *call, VkResult r)
{
    app_fail(app, EXIT_VULKAN, "%s:%d: %s failed: %s (%d)", file, line, call, vk_result_name(r), (int)r);
}

static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                       VkDebugUtilsMessageTypeFlagsEXT type,
                                                       const VkDebugUtilsMessengerCallbackDataEXT *data,
                                                       void *user)
{
    VkCtx *vk = user;
    const char *sev = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    const char *kind = (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)    ? "validation"
                       : (type & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                                                                   : "general";
    fprintf(stderr, "weaver-render: %s %s: %s\n", kind, sev, data && data->pMessage ? data->pMessage : "?");
    vk->validation_messages++;
    return VK_FALSE; /* never abort the call: the exit code reports it */
}

static int has_layer(const char *name)
{
    uint32_t n = 0;
    if (vkEnumerateInstanceLayerProperties(&n, NULL) != VK_SUCCESS || n == 0)
        return 0;
    VkLayerProperties *props = calloc(n, sizeof *props);
    int found = 0;
    if (props && vkEnumerateInstanceLayerProperties(&n, props) >= 0)
        for (uint32_t i = 0; i < n; i++)
            found |= strcmp(props[i].layerName, name) == 0;
    free(props);
    return found;
}

static int has_instance_extension(const char *layer, const char *name)
{
    uint32_t n = 0;
    if (vkEnumerateInstanceExtensionProperties(layer, &n, NULL) != VK_SUCCESS || n == 0)
        return 0;
    VkExtensionProperties *props = calloc(n, sizeof *props);
    int found = 0;
    if (props && vkEnumerateInstanceExtensionProperties(layer, &n, props) >= 0)
        for (uint32_t i = 0; i < n; i++)
            found |= strcmp(props[i].extensionName, name) == 0;
    free(props);
    return found;
}

static int has_device_extension(VkPhysicalDevice pd, const char *name)
{
    uint32_t n = 0;
    if (vkEnumerateDeviceExtensionProperties(pd, NULL, &n, NULL) != VK_SUCCESS || n == 0)
        return 0;
    VkExtensionProperties *props = calloc(n, sizeof *props);
    int found = 0;
    if (props && vkEnumerateDeviceExtensionProperties(pd, NULL, &n, props) >= 0)
        for (uint32_t i = 0; i < n; i++)
            found |= strcmp(props[i].extensionName, name) == 0;
    free(props);
    return found;
}

/* Instance layers and extensions: the preview's surface extensions, plus
 * the validation layer and debug utils under --validation. */
typedef struct {
    const char *layers[1];
    const char *extensions[17];
    uint32_t layer_count, extension_count;
} InstanceNames;

static void instance_names(App *app, InstanceNames *names)
{
    VkCtx *vk = &app->vk;
    names->layer_count = names->extension_count = 0;
    for (uint32_t i = 0; i < vk->instance_extension_count && i < 16; i++)
        names->extensions[names->extension_count++] = vk->instance_extensions[i];
    if (!app->opt.validation)
        return;
    if (!has_layer(VALIDATION_LAYER))
        app_fail(app, EXIT_MISSING, "--validation: layer %s is not installed "
                 "(apt-get install vulkan-validationlayers)", VALIDATION_LAYER);
    if (!has_instance_extension(NULL, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !has_instance_extension(VALIDATION_LAYER, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
        app_fail(app, EXIT_MISSING, "--validation: instance extension %s is not available",
                 VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    names->layers[names->layer_count++] = VALIDATION_LAYER;
    names->extensions[names->extension_count++] = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
}

static VkDebugUtilsMessengerCreateInfoEXT messenger_create_info(VkCtx *vk)
{
    return (VkDebugUtilsMessengerCreateInfoEXT){
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = on_debug_message,
        .pUserData = vk,
    };
}

static void create_messenger(App *app, const VkDebugUtilsMessengerCreateInfoEXT *info)
{
    VkCtx *vk = &app->vk;
    PFN_vkCreateDebugUtilsMessengerEXT create =
        (PFN_vkCreateDebugUtilsMessengerEXT)vkGetInstanceProcAddr(vk->instance, "vkCreateDebugUtilsMessengerEXT");
    if (!create)
        app_fail(app, EXIT_MISSING, "--validation: vkCreateDebugUtilsMessengerEXT unavailable");
    VK_CHECK(app, create(vk->instance, info, NULL, &vk->messenger));
}

static void create_instance(App *app)
{
    VkCtx *vk = &app->vk;
    InstanceNames names;
    instance_names(app, &names);
    VkApplicationInfo app_info = {
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = "weaver-render",
        .applicationVersion = 1,
        .pEngineName = "weaver",
        .engineVersion = 1,
        .apiVersion = VK_API_VERSION_1_1,
    };
    /* Chained into the instance so that messages from vkCreateInstance and
     * vkDestroyInstance themselves are counted too. */
    VkDebugUtilsMessengerCreateInfoEXT messenger_info = messenger_create_info(vk);
    VkInstanceCreateInfo info = {
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pNext = app->opt.validation ? &messenger_info : NULL,
        .pApplicationInfo = &app_info,
        .enabledLayerCount = names.layer_count,
        .ppEnabledLayerNames = names.layers,
        .enabledExtensionCount = names.extension_count,
        .ppEnabledExtensionNames = names.extensions,
    };
    VkResult r = vkCreateInstance(&info, NULL, &vk->instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_LAYER_NOT_PRESENT ||
        r == VK_ERROR_EXTENSION_NOT_PRESENT)
        app_fail(app, EXIT_MISSING, "vkCreateInstance: %s (no Vulkan 1.1 driver or layer; for lavapipe "
                 "install mesa-vulkan-drivers and set VK_DRIVER_FILES)", vk_result_name(r));
    if (r != VK_SUCCESS) {
        vk->instance = VK_NULL_HANDLE;
        vk_fail(app, __FILE__, __LINE__, "vkCreateInstance", r);
    }
    if (app->opt.validation)
        create_messenger(app, &messenger_info);
}

static int is_lavapipe(const VkPhysicalDeviceProperties *p)
{
    return p->deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU || strstr(p->deviceName, "llvmpipe") != NULL;
}

/* Index of the device --device asks for among the n enumerated, or -1. */
static int choose_device(App *app, const VkPhysicalDevice *devices, uint32_t n)
{
    if (app->opt.device == DEVICE_ANY)
        return 0;
    if (app->opt.device == DEVICE_INDEX)
        return app->opt.device_index < n ? (int)app->opt.device_index : -1;
    for (uint32_t i = 0; i < n; i++) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devices[i], &p);
        if (is_lavapipe(&p))
            return (int)i;
    }
    return -1;
}

static void select_physical_device(App *app)
{
    VkCtx *vk = &app->vk;
    uint32_t n = 0;
    VK_CHECK(app, vkEnumeratePhysicalDevices(vk->instance, &n, NULL));
    if (n == 0)
        app_fail(app, EXIT_MISSING, "no Vulkan physical devices (for lavapipe install mesa-vulkan-drivers "
                 "and set VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json)");
    VkPhysicalDevice *devices = calloc(n, sizeof *devices);
    if (!devices)
        app_fail(app, EXIT_VULKAN, "out of memory");
    VkResult r = vkEnumeratePhysicalDevices(vk->instance, &n, devices);
    if (r != VK_SUCCESS) {
        free(devices);
        vk_fail(app, __FILE__, __LINE__, "vkEnumeratePhysicalDevices", r);
    }
    int chosen = choose_device(app, devices, n);
    if (chosen >= 0)
        vk->physical = devices[chosen];
    free(devices);
    if (chosen < 0) {
        if (app->opt.device == DEVICE_INDEX)
            app_fail(app, EXIT_MISSING, "--device %u: only %u device(s) present", app->opt.device_index, n);
        /* Timings are only comparable on the CPU rasteriser, so never
         * quietly render on whatever GPU happens to be first. */
        app_fail(app, EXIT_MISSING, "no lavapipe (llvmpipe / CPU) device among %u device(s); install "
                 "mesa-vulkan-drivers, set VK_DRIVER_FILES, or pass --device any", n);
    }
}

static void read_device_properties(App *app)
{
    VkCtx *vk = &app->vk;
    vkGetPhysicalDeviceProperties(vk->physical, &vk->props);
    vkGetPhysicalDeviceMemoryProperties(vk->physical, &vk->memory);
    if (vk->props.apiVersion < VK_API_VERSION_1_1)
        app_fail(app, EXIT_MISSING, "device %s only supports Vulkan %u.%u; 1.1 is required",
                 vk->props.deviceName, VK_API_VERSION_MAJOR(vk->props.apiVersion),
                 VK_API_VERSION_MINOR(vk->props.apiVersion));

    if (has_device_extension(vk->physical, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
        VkPhysicalDeviceDriverProperties driver = {.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 p2 = {.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          .pNext = &driver};
        vkGetPhysicalDeviceProperties2(vk->physical, &p2);
        snprintf(vk->driver_info, sizeof vk->driver_info, "%s %s", driver.driverName, driver.driverInfo);
    }
}

static void select_queue_family(App *app)
{
    VkCtx *vk = &app->vk;
    uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(vk->physical, &qn, NULL);
    VkQueueFamilyProperties *families = calloc(qn ? qn : 1, sizeof *families);
    if (!families)
        app_fail(app, EXIT_VULKAN, "out of memory");
    vkGetPhysicalDeviceQueueFamilyProperties(vk->physical, &qn, families);
    int family = -1;
    for (uint32_t i = 0; i < qn && family < 0; i++)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)
            family = (int)i;
    if (family >= 0)
        vk->timestamp_valid_bits = families[family].timestampValidBits;
    free(families);
    if (family < 0)
        app_fail(app, EXIT_MISSING, "device %s has no graphics queue", vk->props.deviceName);
    vk->queue_family = (uint32_t)family;
}

static void pick_device(App *app)
{
    select_physical_device(app);
    read_device_properties(app);
    select_queue_family(app);
}

void vk_context_create(App *app)
{
    VkCtx *vk = &app->vk;
    create_instance(app);
    if (vk->create_surface)
        vk->create_surface(app);
    pick_device(app);
    if (vk->surface) {
        VkBool32 present = VK_FALSE;
        VK_CHECK(app, vkGetPhysicalDeviceSurfaceSupportKHR(vk->physical, vk->queue_family, vk->surface, &present));
        if (!present)
            app_fail(app, EXIT_MISSING, "--window: %s cannot present to this window from its graphics queue",
                     vk->props.deviceName);
    }
    const char *device_extensions[] = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    if (vk->want_swapchain && !has_device_extension(vk->physical, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
        app_fail(app, EXIT_MISSING, "--window: device %s has no %s", vk->props.deviceName,
                 VK_KHR_SWAPCHAIN_EXTENSION_NAME);

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info = {
        .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
        .queueFamilyIndex = vk->queue_family,
        .queueCount = 1,
        .pQueuePriorities = &priority,
    };
    VkDeviceCreateInfo device_info = {
        .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
        .queueCreateInfoCount = 1,
        .pQueueCreateInfos = &queue_info,
        .enabledExtensionCount = vk->want_swapchain ? 1 : 0,
        .ppEnabledExtensionNames = device_extensions,
    };
    VK_CHECK(app, vkCreateDevice(vk->physical, &device_info, NULL, &vk->device));
    vkGetDeviceQueue(vk->device, vk->queue_family, 0, &vk->queue);

    VkCommandPoolCreateInfo pool_info = {
        .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
        .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
        .queueFamilyIndex = vk->queue_family,
    };
    VK_CHECK(app, vkCreateCommandPool(vk->device, &pool_info, NULL, &vk->command_pool));
}

void vk_context_destroy(VkCtx *vk)
{
    if (vk->device) {
        vkDeviceWaitIdle(vk->device);
        if (vk->command_pool)
            vkDestroyCommandPool(vk->device, vk->command_pool, NULL);
        vkDestroyDevice(vk->device, NULL);
    }
    if (vk->surface)
        vkDestroySurfaceKHR(vk->instance, vk->surface, NULL);
    if (vk->messenger) {
        PFN_vkDestroyDebugUtilsMessengerEXT destroy =
            (PFN_vkDestroyDebugUtilsMessengerEXT)vkGetInstanceProcAddr(vk->instance,
                                                                       "vkDestroyDebugUtilsMessengerEXT");
        if (destroy)
            destroy(vk->instance, vk->messenger, NULL);
    }
    if (vk->instance)
        vkDestroyInstance(vk->instance, NULL);
    unsigned messages = vk->validation_messages;
    memset(vk, 0, sizeof *vk);
    vk->validation_messages = messages;
}

int vk_find_memory_type(const VkCtx *vk, uint32_t type_bits, VkMemoryPropertyFlags want)
{
    for (uint32_t i = 0; i < vk->memory.memoryTypeCount; i++)
        if ((type_bits & (1u << i)) && (vk->memory.memoryTypes[i].propertyFlags & want) == want)
            return (int)i;
    return -1;
}

void vk_describe_device(const VkCtx *vk, char *out, size_t out_len)
{
    uint32_t d = vk->props.driverVersion, a = vk->props.apiVersion;
    unsigned dmaj, dmin, dpat;
    if (vk->props.vendorID == 0x10DE) { /* NVIDIA packs 10.8.8.6 bits */
        dmaj = d >> 22; dmin = (d >> 14) & 0xff; dpat = (d >> 6) & 0xff;
    } else {
        dmaj = VK_API_VERSION_MAJOR(d); dmin = VK_API_VERSION_MINOR(d); dpat = VK_API_VERSION_PATCH(d);
    }
    snprintf(out, out_len, "%s (driver %u.%u.%u, api %u.%u.%u)", vk->props.deviceName, dmaj, dmin, dpat,
             VK_API_VERSION_MAJOR(a), VK_API_VERSION_MINOR(a), VK_API_VERSION_PATCH(a));
}
