find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)

set(SHADERS quad.vert const.frag tex.vert tex2d.frag cube.frag ubo.vert ubo.frag
            shadow.vert shadowmain.vert shadowmain.frag)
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

# Test cases live in harness_test.py; each runs as its own CTest test.
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/harness_test.py --list
  OUTPUT_VARIABLE CASES OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness_test.py)
string(REPLACE "\n" ";" CASES "${CASES}")

set(LVP_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
foreach(case ${CASES})
  add_test(NAME ${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/harness_test.py
                   --bin $<TARGET_FILE:weaver-render> --spv ${SPV_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work ${case})
  # Forces Mesa's lavapipe whatever else is installed (both loader spellings).
  set_tests_properties(${case} PROPERTIES
    ENVIRONMENT "VK_DRIVER_FILES=${LVP_ICD};VK_ICD_FILENAMES=${LVP_ICD}"
    TIMEOUT 120
    SKIP_RETURN_CODE 77)
endforeach()
