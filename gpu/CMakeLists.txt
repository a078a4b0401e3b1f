# The Vulkan compute backend. Shaders are compiled at build time, one custom command each,
# depending on the shared headers; the SPIR-V lives in the build tree (never committed) and the
# library finds it through RASTER_SPIRV_DIR (compile definition; the environment overrides it).
find_package(Vulkan REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(RASTER_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(RASTER_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
set(RASTER_SHADER_HEADERS ${RASTER_SHADER_DIR}/raster_shared.h ${RASTER_SHADER_DIR}/gpu_shared.h
    ${RASTER_SHADER_DIR}/common.glsl ${RASTER_SHADER_DIR}/shade.glsl
    ${RASTER_SHADER_DIR}/binning.glsl)
set(RASTER_SPIRV_FILES)
foreach(stage vertex_stage triangle_setup binning tile_list rasterizer wireframe shading)
  set(spv ${RASTER_SPIRV_DIR}/${stage}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RASTER_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -I${RASTER_SHADER_DIR}
            -o ${spv} ${RASTER_SHADER_DIR}/${stage}.comp
    DEPENDS ${RASTER_SHADER_DIR}/${stage}.comp ${RASTER_SHADER_HEADERS}
    COMMENT "glslangValidator ${stage}.comp"
    VERBATIM)
  list(APPEND RASTER_SPIRV_FILES ${spv})
endforeach()
# The float64 numeric variant's stages, compiled apart so that only they declare the Float64
# capability (loaded only on devices with shaderFloat64; docs/study.md).
foreach(stage triangle_setup rasterizer shading)
  set(spv ${RASTER_SPIRV_DIR}/${stage}_f64.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RASTER_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -DFLOAT64_EDGES -I${RASTER_SHADER_DIR}
            -o ${spv} ${RASTER_SHADER_DIR}/${stage}.comp
    DEPENDS ${RASTER_SHADER_DIR}/${stage}.comp ${RASTER_SHADER_HEADERS}
    COMMENT "glslangValidator ${stage}.comp (float64)"
    VERBATIM)
  list(APPEND RASTER_SPIRV_FILES ${spv})
endforeach()
# vk-raster's graphics shaders (the driver's own rasterizer; docs/vk-raster.md), as NAME.vert.spv
# and NAME.frag.spv.
foreach(shader vk_raster.vert vk_raster.frag vk_raster_wire.vert vk_raster_wire.frag)
  set(spv ${RASTER_SPIRV_DIR}/${shader}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RASTER_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -I${RASTER_SHADER_DIR}
            -o ${spv} ${RASTER_SHADER_DIR}/${shader}
    DEPENDS ${RASTER_SHADER_DIR}/${shader} ${RASTER_SHADER_DIR}/raster_shared.h ${RASTER_SHADER_DIR}/vk_raster_shared.h
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND RASTER_SPIRV_FILES ${spv})
endforeach()
# Their perspective variants (clip-space positions, perspective-correct attributes).
foreach(shader vk_raster.vert vk_raster.frag)
  string(REPLACE "vk_raster." "vk_raster_persp." out ${shader})
  set(spv ${RASTER_SPIRV_DIR}/${out}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RASTER_SPIRV_DIR}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -DPERSPECTIVE -I${RASTER_SHADER_DIR}
            -o ${spv} ${RASTER_SHADER_DIR}/${shader}
    DEPENDS ${RASTER_SHADER_DIR}/${shader} ${RASTER_SHADER_DIR}/raster_shared.h ${RASTER_SHADER_DIR}/vk_raster_shared.h
    COMMENT "glslangValidator ${shader} (perspective)"
    VERBATIM)
  list(APPEND RASTER_SPIRV_FILES ${spv})
endforeach()
add_custom_target(raster_shaders ALL DEPENDS ${RASTER_SPIRV_FILES})
set(RASTER_SPIRV_FILES ${RASTER_SPIRV_FILES} PARENT_SCOPE)  # installed by the top level

add_library(raster_gpu STATIC vk_check.cpp instance.cpp keep_drivers_loaded.cpp validation_messenger.cpp mapped_buffer.cpp host_import.cpp shader_module.cpp headless_device.cpp gpu_context.cpp gpu_renderer.cpp
  present_device.cpp swapchain.cpp presenter.cpp letterbox.cpp)
target_include_directories(raster_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_gpu PUBLIC raster_frame Vulkan::Vulkan)
target_compile_definitions(raster_gpu PRIVATE RASTER_SPIRV_DIR="${RASTER_SPIRV_DIR}")
if(RASTER_SANITIZE)
  target_compile_definitions(raster_gpu PRIVATE RASTER_LEAK_SWITCH)  # gpu.asan.deliberate_leak_is_caught
endif()
add_dependencies(raster_gpu raster_shaders)
