/* Linked into sanitizer builds only (WEAVER_SANITIZE=ON).
 *
 * The Vulkan loader dlcloses the driver (lavapipe) and the layers in
 * vkDestroyInstance, before LeakSanitizer runs at exit. LeakSanitizer then
 * cannot name the library a leaked block came from ("<unknown module>"),
 * so tests/lsan.supp could not tell Mesa's and LLVM's own leaks from ours.
 * This definition interposes on libc's dlclose for the whole process (the
 * executable comes first in symbol lookup) and keeps every library mapped
 * until exit; the loader does not use the handle afterwards. The loader
 * 1.3.239 in Debian 12 has no switch for this (later loaders read
 * VK_LOADER_DISABLE_DYNAMIC_LIBRARY_UNLOADING). */
int dlclose(void *handle);

int dlclose(void *handle)
{
    (void)handle;
    return 0;
}
