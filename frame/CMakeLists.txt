# What the backends share and return: the framebuffer, the frame's counts and object ranges, and
# the frame plan (what a frame leaves out). Neither the reference rasterizer nor Vulkan.
add_library(raster_frame STATIC frame_result.cpp frame_plan.cpp left_out.cpp single_cover.cpp)
target_include_directories(raster_frame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_frame PUBLIC raster_scene)
