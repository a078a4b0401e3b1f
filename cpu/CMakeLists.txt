add_library(raster_cpu STATIC
  vertex_stage.cpp
  triangle_setup.cpp
  renderer.cpp
  parallel.cpp
  numeric_variant.cpp
  variant_renderer.cpp
  variant_coverage.cpp
  watertight.cpp
  triangle_file.cpp
  verdict_input.cpp)
target_include_directories(raster_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(raster_cpu PUBLIC raster_frame PRIVATE PkgConfig::GMPXX Threads::Threads nlohmann_json::nlohmann_json)
