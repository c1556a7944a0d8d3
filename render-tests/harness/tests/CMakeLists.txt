find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)

set(SHADERS quad.vert const.frag tex.vert tex2d.frag cube.frag ubo.vert ubo.frag
            shadow.vert shadowmain.vert shadowmain.frag nested.frag)
set(SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spv)
set(SPV_FILES)
foreach(shader ${SHADERS})
  set(spv ${SPV_DIR}/${shader}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --quiet ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader} -o ${spv}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND SPV_FILES ${spv})
endforeach()
add_custom_target(test_shaders ALL DEPENDS ${SPV_FILES})

set(LVP_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
# Forces Mesa's lavapipe whatever else is installed (both loader spellings).
set(TEST_ENV "VK_DRIVER_FILES=${LVP_ICD}" "VK_ICD_FILENAMES=${LVP_ICD}")
if(WEAVER_SANITIZE)
  # Any sanitizer report ends the run with exit code 86, which no test
  # accepts (1 would pass for "bad input"); the scripts also fail on any
  # sanitizer text in stderr. LeakSanitizer runs as part of ASan at exit.
  list(APPEND TEST_ENV
       "ASAN_OPTIONS=halt_on_error=1:exitcode=86:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
       "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=86")
endif()

# Test cases live in the scripts; each runs as its own CTest test.
# harness_test.py: rendering and malformed-input cases; fuzz_test.py: the
# mutation fuzz of every input and its regression cases.
foreach(script harness_test.py fuzz_test.py)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} --list
    OUTPUT_VARIABLE CASES OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  string(REPLACE "\n" ";" CASES "${CASES}")
  foreach(case ${CASES})
    # The binary is this build folder's own, so build/ and build-sanitize/
    # each test what they built.
    add_test(NAME ${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                     --bin $<TARGET_FILE:weaver-render> --spv ${SPV_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work ${case})
    # The fuzz cases run a thousand mutants each, several times slower
    # under the sanitizers.
    if(script STREQUAL "fuzz_test.py")
      set(timeout 300)
    else()
      set(timeout 120)
    endif()
    set_tests_properties(${case} PROPERTIES
      ENVIRONMENT "${TEST_ENV}"
      TIMEOUT ${timeout}
      SKIP_RETURN_CODE 77)
  endforeach()
endforeach()
