# raster_add_shader(SOURCE OUT [DEFINE D] [DEPENDS headers...]): compiles shaders/SOURCE to
# RASTER_SPIRV_DIR/OUT.spv with glslangValidator (Vulkan 1.2), at build time, and adds it to the
# global property RASTER_SPIRV_FILES (installed by the top level). The compute backend (gpu/) and
# vk-raster (vk_raster/) each compile their own shaders with it into the one folder the shader
# loader reads (gpu/shader_module.cpp).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(RASTER_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(RASTER_SPIRV_DIR ${PROJECT_BINARY_DIR}/gpu/spirv)

function(raster_add_shader source out)
  cmake_parse_arguments(ARG "" "DEFINE" "DEPENDS" ${ARGN})
  set(spv ${RASTER_SPIRV_DIR}/${out}.spv)
  set(define)
  set(note "")
  if(ARG_DEFINE)
    set(define -D${ARG_DEFINE})
    set(note " (${ARG_DEFINE})")
  endif()
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RASTER_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 ${define} -I${RASTER_SHADER_DIR}
            -o ${spv} ${RASTER_SHADER_DIR}/${source}
    DEPENDS ${RASTER_SHADER_DIR}/${source} ${ARG_DEPENDS}
    COMMENT "glslangValidator ${source}${note}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY RASTER_SPIRV_FILES ${spv})
  set(RASTER_SHADER_OUTPUTS ${RASTER_SHADER_OUTPUTS} ${spv} PARENT_SCOPE)
endfunction()
