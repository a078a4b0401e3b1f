# GPU backend tests: CPU vs GPU agreement (GoogleTest under ctest). They need a Vulkan device
# (lavapipe is enough) and FAIL, not skip, without one. Every case runs with the Khronos
# validation layer (RASTER_VALIDATION=1); a render fails on any validation message.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(raster_gpu_tests gpu_agreement_test.cpp gpu_edge_cases_test.cpp gpu_leave_out_test.cpp gpu_test_util.cpp)
target_link_libraries(raster_gpu_tests PRIVATE raster_gpu raster_cpu raster_compare GTest::gtest_main)
# For ../test_support.h (its window-units scene, and the cpu tests' scene list for the leave-out sweep).
target_compile_definitions(raster_gpu_tests PRIVATE RASTER_ASSET_DIR="${RASTER_ASSET_DIR}" RASTER_BINARY="$<TARGET_FILE:raster>")
# Under the asan preset these run with LeakSanitizer on: Mesa 22.3's lavapipe and the validation
# layer leak nothing here. (Should a driver leak, add ASAN_OPTIONS=detect_leaks=0 below.)
gtest_discover_tests(raster_gpu_tests
  TEST_PREFIX "gpu."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 600 LABELS gpu)

# vk-raster apart: lavapipe's graphics path (Mesa 22.3) leaks 112 bytes in 2 allocations once per
# process, whatever the number of frames (measured: 1 frame or a 48-case compare alike), from
# inside the unloaded driver. LeakSanitizer is off for these tests only (docs/vk-raster.md; in
# the executable, __asan_default_options, as a list in ENVIRONMENT would be split here); ASan's
# other checks and the validation layer stay on.
add_executable(raster_vk_raster_tests vk_raster_test.cpp gpu_test_util.cpp)
target_link_libraries(raster_vk_raster_tests PRIVATE raster_gpu raster_vk_raster raster_cpu raster_compare GTest::gtest_main)
target_compile_definitions(raster_vk_raster_tests PRIVATE RASTER_ASSET_DIR="${RASTER_ASSET_DIR}" RASTER_BINARY="$<TARGET_FILE:raster>")
gtest_discover_tests(raster_vk_raster_tests
  TEST_PREFIX "gpu."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 600 LABELS gpu)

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
set_tests_properties(gpu.cli.vk_raster_renders_and_reports
  PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0" LABELS gpu)
