add_library(raster_scene STATIC
  obj_loader.cpp
  procedural_mesh.cpp
  texture.cpp
  scene_file.cpp
  transforms.cpp
  image_io.cpp
  mesh_shape.cpp
  install_dirs.cpp)
target_include_directories(raster_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(raster_scene PUBLIC glm::glm PRIVATE PkgConfig::GMPXX tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json PkgConfig::STB)
target_compile_definitions(raster_scene PRIVATE RASTER_ASSET_DIR="${RASTER_ASSET_DIR}"
                                                 RASTER_SHARED_ASSET_DIR="${RASTER_SHARED_ASSET_DIR}")
# The installed layout (top-level CMakeLists.txt): the data folder relative to the binary's.
target_compile_definitions(raster_scene PRIVATE RASTER_INSTALL_DATA_REL="${RASTER_INSTALL_DATA_REL}")
