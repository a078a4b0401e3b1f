add_executable(raster main.cpp render_command.cpp frame_outputs.cpp)
target_link_libraries(raster PRIVATE raster_cpu CLI11::CLI11 nlohmann_json::nlohmann_json)
