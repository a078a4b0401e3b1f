find_package(glfw3 3.3 REQUIRED)
add_executable(raster
  main.cpp
  steady_allocator.cpp
  render_command.cpp
  compare_command.cpp
  exec_backend.cpp
  compare_merge.cpp
  study_command.cpp
  bench_command.cpp
  bench_anchor.cpp
  bench_report.cpp
  devices_command.cpp
  frame_outputs.cpp
  view_command.cpp
  view_window.cpp
  view_frame.cpp)
target_link_libraries(raster PRIVATE raster_backends raster_compare raster_view_logic CLI11::CLI11 nlohmann_json::nlohmann_json glfw)

# The window's pure logic (keys, title, animation, scene choice), also linked by its unit tests.
add_library(raster_view_logic STATIC viewer_state.cpp view_animation.cpp view_scenes.cpp scene_choice.cpp)
target_include_directories(raster_view_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_view_logic PUBLIC raster_cpu raster_compare)

# The backends by name (cpu, gpu, vk-raster, their variants), one long-lived object per run;
# also linked by the frame-after-frame test (tests/gpu/frame_sequence_test.cpp).
add_library(raster_backends STATIC backends.cpp)
target_include_directories(raster_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_backends PUBLIC raster_cpu raster_gpu raster_vk_raster raster_compare)
