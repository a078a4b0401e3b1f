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

# CI's cross-check: raster compare, the CPU reference against the GPU backend on the device
# (lavapipe), over the bundled scene set in all 8 modes, validation layers on. It fails on any
# coverage or visibility disagreement (and on the other classes' default limits); the HTML
# report is kept as a folder of files in the build tree.
add_test(NAME compare.ci_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/ci.json
          --threshold coverage=0 --threshold visibility=0 --out ${PROJECT_BINARY_DIR}/compare-report-ci)
set_tests_properties(compare.ci_scene_set PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 1800 LABELS gpu)
