# vk-raster (docs/vk-raster.md), the driver's own rasterizer, apart from gpu/: it runs the
# contract's vertex stage and triangle setup on the host from cpu/ (for the window coordinates,
# the cull counts and the wireframe's outlines), so it links raster_cpu, which raster_gpu does
# not. Its graphics shaders (shaders/vk_raster*.vert, .frag) go to the same folder as the compute
# backend's, as NAME.vert.spv and NAME.frag.spv; the perspective ones are built with -DPERSPECTIVE
# (clip-space positions, perspective-correct attributes).
include(${PROJECT_SOURCE_DIR}/cmake/shaders.cmake)
set(RASTER_SHADER_OUTPUTS)
set(vk_raster_headers ${RASTER_SHADER_DIR}/raster_shared.h ${RASTER_SHADER_DIR}/vk_raster_shared.h)
foreach(shader vk_raster.vert vk_raster.frag vk_raster_wire.vert vk_raster_wire.frag)
  raster_add_shader(${shader} ${shader} DEPENDS ${vk_raster_headers})
endforeach()
foreach(shader vert frag)
  raster_add_shader(vk_raster.${shader} vk_raster_persp.${shader} DEFINE PERSPECTIVE DEPENDS ${vk_raster_headers})
endforeach()
add_custom_target(raster_vk_raster_shaders ALL DEPENDS ${RASTER_SHADER_OUTPUTS})

add_library(raster_vk_raster STATIC vk_raster.cpp vk_raster_frame.cpp vk_raster_device.cpp vk_raster_pipeline.cpp
  vk_raster_attachments.cpp)
target_include_directories(raster_vk_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_vk_raster PUBLIC raster_gpu raster_cpu)
add_dependencies(raster_vk_raster raster_vk_raster_shaders)
