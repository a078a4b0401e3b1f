# vk-raster (docs/vk-raster.md), the driver's own rasterizer, apart from gpu/: it runs the
# contract's vertex stage and triangle setup on the host from cpu/ (for the window coordinates,
# the cull counts and the wireframe's outlines), so it links raster_cpu, which raster_gpu does
# not. Its shaders are compiled with the others in gpu/CMakeLists.txt.
add_library(raster_vk_raster STATIC vk_raster.cpp vk_raster_pipeline.cpp)
target_include_directories(raster_vk_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_vk_raster PUBLIC raster_gpu raster_cpu)
add_dependencies(raster_vk_raster raster_shaders)
