add_library(raster_cpu STATIC
  vertex_stage.cpp
  triangle_setup.cpp
  renderer.cpp
  numeric_variant.cpp
  variant_renderer.cpp
  variant_coverage.cpp
  watertight.cpp)
target_include_directories(raster_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_cpu PUBLIC raster_frame PRIVATE PkgConfig::GMPXX)
