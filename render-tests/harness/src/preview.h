/* Optional on-screen preview (--window): shows the offscreen result in a
 * GLFW window through a swapchain. Built only when CMake finds glfw3. */
#ifndef WEAVER_PREVIEW_H
#define WEAVER_PREVIEW_H

struct App;

/* Before vk_context_create: opens the window, requests surface extensions. */
void preview_prepare(struct App *app);
/* After offscreen_create: renders and presents until the window is closed,
 * or for exactly --frames frames when that option was given. */
void preview_run(struct App *app);
void preview_destroy_swapchain(struct App *app);
void preview_destroy_window(struct App *app);

#endif
