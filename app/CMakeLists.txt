add_executable(raster
  main.cpp
  render_command.cpp
  compare_command.cpp
  scene_choice.cpp
  backends.cpp
  devices_command.cpp
  frame_outputs.cpp)
target_link_libraries(raster PRIVATE raster_cpu raster_gpu raster_compare CLI11::CLI11 nlohmann_json::nlohmann_json)
