add_executable(raster main.cpp render_command.cpp frame_outputs.cpp devices_command.cpp)
target_link_libraries(raster PRIVATE raster_cpu raster_gpu CLI11::CLI11 nlohmann_json::nlohmann_json)
