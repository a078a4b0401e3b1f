# The generator of the project's own assets; `cmake --build ... --target assets` rewrites the
# committed files in this folder, and a test checks they are its current output.
add_executable(raster_make_assets generate_assets.cpp)
target_link_libraries(raster_make_assets PRIVATE raster_scene)
add_custom_target(assets COMMAND raster_make_assets ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS raster_make_assets)

# The stiff set's meshes and textures (assets/scenes/sets/stiff.json); `--target stiff_assets`
# rewrites them, and test_assets checks the committed files are its current output.
add_executable(raster_make_stiff_assets generate_stiff.cpp)
target_link_libraries(raster_make_stiff_assets PRIVATE raster_scene)
add_custom_target(stiff_assets COMMAND raster_make_stiff_assets ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS raster_make_stiff_assets)
