# GPU backend tests: CPU vs GPU agreement (GoogleTest under ctest). They need a Vulkan device
# (lavapipe is enough) and FAIL, not skip, without one. Every case runs with the Khronos
# validation layer (RASTER_VALIDATION=1); a render fails on any validation message.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(raster_gpu_tests gpu_agreement_test.cpp gpu_edge_cases_test.cpp gpu_test_util.cpp)
target_link_libraries(raster_gpu_tests PRIVATE raster_gpu GTest::gtest_main)
target_compile_definitions(raster_gpu_tests PRIVATE RASTER_SHARED_ASSET_DIR="${RASTER_SHARED_ASSET_DIR}")
# Under the asan preset these run with LeakSanitizer on: Mesa 22.3's lavapipe and the validation
# layer leak nothing here. (Should a driver leak, add ASAN_OPTIONS=detect_leaks=0 below.)
gtest_discover_tests(raster_gpu_tests
  TEST_PREFIX "gpu."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 600 LABELS gpu)
