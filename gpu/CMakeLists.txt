# The Vulkan compute backend, and the Vulkan pieces vk-raster and the window share. Its shaders
# are compiled at build time (cmake/shaders.cmake), one custom command each, depending on the
# shared headers; the SPIR-V lives in the build tree (never committed) and the library finds it
# through RASTER_SPIRV_DIR (compile definition; the environment overrides it).
find_package(Vulkan REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/shaders.cmake)

set(RASTER_SHADER_HEADERS ${RASTER_SHADER_DIR}/raster_shared.h ${RASTER_SHADER_DIR}/gpu_shared.h
    ${RASTER_SHADER_DIR}/common.glsl ${RASTER_SHADER_DIR}/shade.glsl
    ${RASTER_SHADER_DIR}/binning.glsl)
set(RASTER_SHADER_OUTPUTS)
foreach(stage vertex_stage triangle_setup binning tile_list rasterizer wireframe shading)
  raster_add_shader(${stage}.comp ${stage} DEPENDS ${RASTER_SHADER_HEADERS})
endforeach()
# The float64 numeric variant's stages, compiled apart so that only they declare the Float64
# capability (loaded only on devices with shaderFloat64; docs/study.md).
foreach(stage triangle_setup rasterizer shading)
  raster_add_shader(${stage}.comp ${stage}_f64 DEFINE FLOAT64_EDGES DEPENDS ${RASTER_SHADER_HEADERS})
endforeach()
add_custom_target(raster_shaders ALL DEPENDS ${RASTER_SHADER_OUTPUTS})

add_library(raster_gpu STATIC vk_check.cpp instance.cpp keep_drivers_loaded.cpp validation_messenger.cpp mapped_buffer.cpp
  host_import.cpp shader_module.cpp headless_device.cpp gpu_context.cpp command_recorder.cpp descriptor_layout.cpp
  device_buffers.cpp compute_pipelines.cpp scene_geometry.cpp frame_choices.cpp gpu_renderer.cpp
  stages/vertex_stage.cpp stages/triangle_setup.cpp stages/binning.cpp stages/rasterizer.cpp stages/wireframe.cpp
  stages/shading.cpp stages/read_back.cpp
  present_device.cpp swapchain.cpp presenter.cpp letterbox.cpp)
target_include_directories(raster_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_gpu PUBLIC raster_frame Vulkan::Vulkan)
target_compile_definitions(raster_gpu PRIVATE RASTER_SPIRV_DIR="${RASTER_SPIRV_DIR}")
if(RASTER_SANITIZE)
  target_compile_definitions(raster_gpu PRIVATE RASTER_LEAK_SWITCH)  # gpu.asan.deliberate_leak_is_caught
endif()
add_dependencies(raster_gpu raster_shaders)
