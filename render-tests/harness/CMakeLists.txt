cmake_minimum_required(VERSION 3.16)
project(weaver_render C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of tree, e.g. cmake -S render-tests/harness -B render-tests/harness/build")
endif()

find_package(Vulkan REQUIRED)

add_executable(weaver-render
  src/main.c
  src/inputs.c
  src/vk_context.c
  src/offscreen.c
  src/readback.c
  src/control.c)
# clock_gettime and friends are POSIX, not C11.
target_compile_definitions(weaver-render PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(weaver-render PRIVATE -Wall -Wextra -Werror)
target_link_libraries(weaver-render PRIVATE Vulkan::Vulkan m)

# AddressSanitizer + UndefinedBehaviorSanitizer for tests/sanitize.sh: any
# report aborts the run (no recovery), so a test can only pass clean.
option(WEAVER_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(WEAVER_SANITIZE)
  set(WEAVER_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_compile_options(weaver-render PRIVATE ${WEAVER_SANITIZE_FLAGS})
  target_link_options(weaver-render PRIVATE ${WEAVER_SANITIZE_FLAGS})
  # Keeps the driver and layers mapped until exit so that LeakSanitizer can
  # attribute their leaks (see the file, and tests/lsan.supp).
  target_sources(weaver-render PRIVATE src/sanitize_keep_loaded.c)
  message(STATUS "weaver-render: AddressSanitizer and UndefinedBehaviorSanitizer enabled")
endif()

# SPIRV-Tools validates modules before they reach the driver: lavapipe
# crashes on some malformed SPIR-V, and "never crash on bad input" matters
# more than a lean link. Without it only the built-in structural scan runs.
option(WEAVER_SPIRV_TOOLS "Validate SPIR-V with SPIRV-Tools when available" ON)
if(WEAVER_SPIRV_TOOLS)
  find_package(SPIRV-Tools QUIET)
  include(CheckLanguage)
  check_language(CXX)
  if(TARGET SPIRV-Tools-static AND CMAKE_CXX_COMPILER)
    enable_language(CXX) # the static library is C++ and needs libstdc++ at link time
    target_compile_definitions(weaver-render PRIVATE WEAVER_HAVE_SPIRV_TOOLS=1)
    target_link_libraries(weaver-render PRIVATE SPIRV-Tools-static)
    message(STATUS "weaver-render: SPIR-V validation with SPIRV-Tools enabled")
  else()
    message(STATUS "weaver-render: SPIRV-Tools not found, SPIR-V gets the structural scan only")
  endif()
endif()

option(WEAVER_PREVIEW "Build the GLFW --window preview when glfw3 is found" ON)
if(WEAVER_PREVIEW)
  find_package(glfw3 3.3 QUIET)
  if(glfw3_FOUND)
    target_sources(weaver-render PRIVATE src/preview.c)
    target_compile_definitions(weaver-render PRIVATE WEAVER_HAVE_PREVIEW=1)
    target_link_libraries(weaver-render PRIVATE glfw)
    message(STATUS "weaver-render: GLFW preview enabled")
  else()
    message(STATUS "weaver-render: glfw3 not found, building without --window")
  endif()
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
