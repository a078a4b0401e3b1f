# GPU backend tests: CPU vs GPU agreement (GoogleTest under ctest). They need a Vulkan device
# (lavapipe is enough) and FAIL, not skip, without one. Every case runs with the Khronos
# validation layer (RASTER_VALIDATION=1); a render fails on any validation message.
find_package(GTest REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/gtest_suites.cmake)

# One executable, one ctest test per suite (gtest_suites.cmake: a process per test spent most of
# the time opening the device). The suites: cpu/gpu agreement on every bundled scene and mode,
# edge cases, leaving out, vk-raster (the driver's own rasterizer) within its documented limits
# and its mapping, and frame after frame on every backend (frame_sequence_test.cpp).
#
# LeakSanitizer stays on for all of them under the asan preset: the driver and the layers are
# kept loaded until exit (gpu/keep_drivers_loaded.h), so what lavapipe still holds at exit is
# reachable, and a leak of the project's is still reported (gpu.asan.deliberate_leak_is_caught).
add_executable(raster_gpu_tests gpu_agreement_test.cpp gpu_edge_cases_test.cpp gpu_leave_out_test.cpp
  vk_raster_test.cpp frame_sequence_test.cpp gpu_test_util.cpp)
target_link_libraries(raster_gpu_tests PRIVATE raster_backends raster_view_logic raster_compare GTest::gtest_main)
# For ../test_support.h (its window-units scene, and the cpu tests' scene list for the leave-out sweep).
target_compile_definitions(raster_gpu_tests PRIVATE RASTER_ASSET_DIR="${RASTER_ASSET_DIR}" RASTER_BINARY="$<TARGET_FILE:raster>")
# The four longest suites (a minute or more each from a cold shader cache) start first.
raster_gtest_suites(raster_gpu_tests gpu HEAVY GpuLeaveOut EdgeCases FrameSequence AllScenesAllModes/Agreement
                    PROPERTIES ENVIRONMENT RASTER_VALIDATION=1 TIMEOUT 900 LABELS gpu)

# Under the asan preset: a leak of the project's own in the GPU host code (RASTER_TEST_LEAK=1
# makes GpuRenderer's constructor drop one allocation, compiled in only with RASTER_SANITIZE)
# must fail a GPU test, with the driver kept loaded as above.
if(RASTER_SANITIZE)
  add_test(NAME gpu.asan.deliberate_leak_is_caught
    COMMAND sh -c "RASTER_TEST_LEAK=1 \"$0\" --gtest_filter=GpuStats.StageTimesPresent >\"$1\" 2>&1; s=$?; cat \"$1\"; test $s -ne 0 && grep -q 'ERROR: LeakSanitizer: detected memory leaks' \"$1\" && grep -q 'GpuRenderer::GpuRenderer' \"$1\""
            $<TARGET_FILE:raster_gpu_tests> ${CMAKE_CURRENT_BINARY_DIR}/deliberate_leak.txt)
  set_tests_properties(gpu.asan.deliberate_leak_is_caught PROPERTIES ENVIRONMENT RASTER_VALIDATION=1 LABELS gpu)
endif()

# The command line: `raster devices` lists at least one usable device; a render with no Vulkan
# driver at all (an ICD list pointing nowhere) fails cleanly with exit status 2 and a message;
# a gpu render under validation writes gpu_stage_ms into --stats-json.
add_test(NAME gpu.cli.devices_lists_a_device COMMAND raster devices)
set_tests_properties(gpu.cli.devices_lists_a_device PROPERTIES PASS_REGULAR_EXPRESSION "^0: ")
add_test(NAME gpu.cli.no_driver_exits_2
  COMMAND sh -c "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json \"$0\" render --backend gpu --mode depth --size 32x32 --out \"$1\"; test $? -eq 2"
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/no_driver.png)
add_test(NAME gpu.cli.stats_json_has_stage_times
  COMMAND sh -c "\"$0\" render --backend gpu --mode texture-smooth --size 96x54 --out \"$1.png\" --stats-json \"$1.json\" && grep -q gpu_stage_ms \"$1.json\" && grep -q '\"backend\": \"gpu\"' \"$1.json\""
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/stats_check)
# vk-raster from the command line: it renders and says its device, subPixelPrecisionBits and line
# mode; without a driver, or with a numeric variant it does not have, exit status 2.
add_test(NAME gpu.cli.vk_raster_renders_and_reports
  COMMAND raster render --backend vk-raster --mode wireframe --size 96x54 --out ${CMAKE_CURRENT_BINARY_DIR}/vk_raster.png)
set_tests_properties(gpu.cli.vk_raster_renders_and_reports PROPERTIES PASS_REGULAR_EXPRESSION "vk-raster: .*subPixelPrecisionBits [0-9]+, wireframe: ")
add_test(NAME gpu.cli.vk_raster_no_driver_exits_2
  COMMAND sh -c "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json \"$0\" render --backend vk-raster --mode depth --size 32x32 --out \"$1\"; test $? -eq 2"
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/no_driver_vk.png)
add_test(NAME gpu.cli.vk_raster_numeric_variant_exits_2
  COMMAND sh -c "\"$0\" render --backend vk-raster --numeric float32 --mode depth --size 32x32 --out \"$1\"; test $? -eq 2"
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/numeric_vk.png)
set_tests_properties(gpu.cli.devices_lists_a_device gpu.cli.no_driver_exits_2 gpu.cli.stats_json_has_stage_times
  gpu.cli.vk_raster_no_driver_exits_2 gpu.cli.vk_raster_numeric_variant_exits_2
  PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" LABELS gpu)
set_tests_properties(gpu.cli.vk_raster_renders_and_reports PROPERTIES ENVIRONMENT RASTER_VALIDATION=1 LABELS gpu)
