find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per topic; each test's comment says why its case is tricky.
set(RASTER_TESTS
  test_top_left
  test_incremental
  test_bresenham
  test_shading
  test_scenes
  test_bad_input
  test_shared_assets
  test_assets
  test_render_command
  test_compare
  test_compare_images)
foreach(name IN LISTS RASTER_TESTS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE raster_cpu raster_compare GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
  target_compile_definitions(${name} PRIVATE
    RASTER_BINARY="$<TARGET_FILE:raster>"
    RASTER_MAKE_ASSETS="$<TARGET_FILE:raster_make_assets>"
    RASTER_ASSET_DIR="${RASTER_ASSET_DIR}"
    RASTER_SHARED_ASSET_DIR="${RASTER_SHARED_ASSET_DIR}")
  add_dependencies(${name} raster raster_make_assets)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
