find_package(GTest REQUIRED)
include(GoogleTest)

# One source file per topic, each test's comment saying why its case is tricky; built as one
# executable (one link, one precompiled header: docs/decisions.md, "Build time"), and one ctest
# test per GoogleTest test.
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
  test_compare_images
  test_compare_ci
  test_guard_band
  test_stiff_coverage
  test_stiff_depth
  test_stiff_numbers
  test_numeric_variants
  test_frame_plan
  test_row_bounds
  test_threads
  test_perspective
  test_left_out
  test_verdicts
  test_verdict_edges)
list(TRANSFORM RASTER_TESTS APPEND .cpp)
add_executable(raster_tests ${RASTER_TESTS})
target_link_libraries(raster_tests PRIVATE raster_cpu raster_compare GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
set_target_properties(raster_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
target_compile_definitions(raster_tests PRIVATE
  RASTER_BINARY="$<TARGET_FILE:raster>"
  RASTER_MAKE_ASSETS="$<TARGET_FILE:raster_make_assets>"
  RASTER_MAKE_STIFF_ASSETS="$<TARGET_FILE:raster_make_stiff_assets>"
  RASTER_ASSET_DIR="${RASTER_ASSET_DIR}"
  RASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(raster_tests raster raster_make_assets raster_make_stiff_assets)
gtest_discover_tests(raster_tests DISCOVERY_TIMEOUT 60)

# CI's cross-check: raster compare, the CPU reference against the GPU backend on the device
# (lavapipe), over the bundled scene set in all 8 modes, validation layers on. It fails on any
# coverage or visibility disagreement (and on the other classes' default limits); the HTML
# report is kept as a folder of files in the build tree.
# Under the sanitizers the compares run a shard of their set (the release build runs them
# whole): every fifth case of the CI sets (cases go scene, mode, angle; with 16 and 14 cases a
# scene, a fifth of them still reaches every mode at both angles, where every second or fourth
# would keep angle 0 only) and every other stiff case. The same commands and
# code paths, checked for memory errors (test_support.h, "SANITIZED").
set(ci_half "")
set(stiff_half "")
set(stiff_quarter "")
if(RASTER_SANITIZE)
  set(ci_half --shard 1/5)
  set(stiff_half --shard 1/2)
  set(stiff_quarter --shard 2/4)  # vk-raster's stiff run: its verdicts' code is the release run's (CI time)
endif()
add_test(NAME compare.ci_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/ci.json ${ci_half}
          --threshold coverage=0 --threshold visibility=0 --out ${PROJECT_BINARY_DIR}/compare-report-ci)
set_tests_properties(compare.ci_scene_set PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 1800 LABELS gpu)
# The stiff set (docs/numerics.md, "Stiff and extreme cases"): CPU and GPU must agree on every pixel of every case.
# Leaving out (docs/numerics.md, "Leaving out"): each backend with and without its frame plan,
# every pixel, buffer and count equal, over the CI and the stiff sets.
foreach(set ci stiff)
  set(half ${stiff_half})
  if(set STREQUAL ci)
    set(half ${ci_half})
  endif()
  add_test(NAME compare.leave_out_cpu_${set}
    COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/${set}.json ${half} --backends cpu-full,cpu --strict
            --out ${PROJECT_BINARY_DIR}/compare-report-leave-out-cpu-${set})
  add_test(NAME compare.leave_out_gpu_${set}
    COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/${set}.json ${half} --backends gpu-full,gpu --strict
            --out ${PROJECT_BINARY_DIR}/compare-report-leave-out-gpu-${set})
  # With synchronization validation too: the tiled resolve's fills and its indirect dispatch are
  # ordered only by barriers.
  set_tests_properties(compare.leave_out_gpu_${set} PROPERTIES
    ENVIRONMENT "RASTER_VALIDATION=1;VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT"
    TIMEOUT 900 LABELS gpu)
endforeach()

# The driver's own rasterizer against the reference (docs/vk-raster.md): the CI scenes, every
# differing pixel judged under the Vulkan rules with the driver's own precision (docs/verdicts.md),
# no error and no limits; the wireframe apart (its lines differ at exact midpoint ties).
add_test(NAME compare.vk_raster_ci_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/vk-raster-ci.json ${ci_half} --backends cpu,vk-raster
          --out ${PROJECT_BINARY_DIR}/compare-report-vk-raster)
add_test(NAME compare.vk_raster_wire_ci_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/vk-raster-wire-ci.json --backends cpu,vk-raster
          --out ${PROJECT_BINARY_DIR}/compare-report-vk-raster-wire)
# Perspective frames (docs/perspective.md): the driver clips, divides and interpolates itself.
add_test(NAME compare.vk_raster_persp_ci_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/vk-raster-persp-ci.json ${ci_half} --backends cpu,vk-raster
          --out ${PROJECT_BINARY_DIR}/compare-report-vk-raster-persp)
# The stiff set judged the same way (docs/verdicts.md): every differing pixel allowed by the
# Vulkan rules; the 16384-wide frame is beyond lavapipe's viewport (docs/vk-raster.md).
add_test(NAME compare.vk_raster_stiff
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/stiff.json ${stiff_quarter} --backends cpu,vk-raster
          --skip fb-16384x16 --out ${PROJECT_BINARY_DIR}/compare-report-vk-raster-stiff)
set_tests_properties(compare.vk_raster_ci_scene_set compare.vk_raster_wire_ci_scene_set compare.vk_raster_persp_ci_scene_set
  compare.vk_raster_stiff PROPERTIES
  ENVIRONMENT RASTER_VALIDATION=1 TIMEOUT 900 LABELS gpu)

add_test(NAME compare.stiff_scene_set
  COMMAND raster compare --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/stiff.json ${stiff_half} --strict
          --out ${PROJECT_BINARY_DIR}/compare-report-stiff)
set_tests_properties(compare.stiff_scene_set PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 600 LABELS gpu)

# raster study (docs/study.md): the small study, all variants on both backends with its images
# kept; then its JSON is validated against docs/study.schema.json (python3-jsonschema) and
# recounted from the images (test_study).
set(RASTER_STUDY_DIR ${PROJECT_BINARY_DIR}/study-ci)
set(study_frames 2)
if(RASTER_SANITIZE)
  set(study_frames 1)  # one timed frame a variant under the sanitizers (the times are not checked)
endif()
add_test(NAME study.ci_run
  COMMAND raster study --set ${PROJECT_SOURCE_DIR}/assets/scenes/sets/study-ci.json --frames ${study_frames} --keep-images --out ${RASTER_STUDY_DIR})
set_tests_properties(study.ci_run PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" FIXTURES_SETUP study_ci TIMEOUT 600 LABELS gpu
  COST 500)  # long: started early (cmake/gtest_suites.cmake, HEAVY)
find_package(Python3 COMPONENTS Interpreter)
# The external backend (docs/external.md): the self adapter (raster render itself) gives 0
# differing pixels with --strict; broken on purpose, each way fails as it should, case by case.
foreach(kind ok yflip column size garbage nopng badpfm badinfo coarse crash exit timeout missing)
  add_test(NAME external.${kind}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/external/check_external.py $<TARGET_FILE:raster>
            ${CMAKE_CURRENT_SOURCE_DIR}/external/external.json ${PROJECT_BINARY_DIR}/external-${kind} ${kind})
  set_tests_properties(external.${kind} PROPERTIES TIMEOUT 120 LABELS external)
endforeach()
set_tests_properties(external.ok PROPERTIES FIXTURES_SETUP external_cases)
# The case and triangle files it wrote, against their schemas (docs/case.schema.json, docs/triangles.schema.json).
add_test(NAME external.case_files_valid
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/external/validate_case_files.py ${PROJECT_SOURCE_DIR}/docs
          ${PROJECT_BINARY_DIR}/external-ok)
set_tests_properties(external.case_files_valid PROPERTIES FIXTURES_REQUIRED external_cases LABELS external)
# The study on perspective frames (docs/perspective.md): fixed variants watertight on cpu and gpu,
# exact on the cpu, the orthographic-only variants not run with the reason.
add_test(NAME study.perspective
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/check_perspective.py $<TARGET_FILE:raster>
          ${CMAKE_CURRENT_SOURCE_DIR}/study/persp.json ${PROJECT_BINARY_DIR}/study-perspective
          ${PROJECT_SOURCE_DIR}/docs/study.schema.json)
set_tests_properties(study.perspective PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 300 LABELS gpu)
add_test(NAME external.study
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/external/check_study.py $<TARGET_FILE:raster>
          ${CMAKE_CURRENT_SOURCE_DIR}/external/study.json ${PROJECT_BINARY_DIR}/external-study
          ${PROJECT_SOURCE_DIR}/docs/study.schema.json)
set_tests_properties(external.study PROPERTIES TIMEOUT 180 LABELS external)
# The adapters in examples/ on four small cases: the worked example (student-raster) gets its
# known faults found, Mesa's OpenGL (gl-raster) the contract's coverage (tests/external/*_expect.json).
foreach(adapter student gl)
  if(TARGET ${adapter}-raster)
    add_test(NAME external.${adapter}_raster
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/external/check_adapter.py $<TARGET_FILE:raster>
              $<TARGET_FILE:${adapter}-raster> ${CMAKE_CURRENT_SOURCE_DIR}/external/adapters.json
              ${PROJECT_BINARY_DIR}/external-${adapter} ${CMAKE_CURRENT_SOURCE_DIR}/external/${adapter}_expect.json)
    set_tests_properties(external.${adapter}_raster PROPERTIES TIMEOUT 120 LABELS external)
  endif()
endforeach()
# raster bench (docs/benchmarks.md, "raster bench") on the cube at 64x64, two modes, two frames a
# cell: every cell's samples and the table; bad options exit 2 with their message and no JSON;
# the llvmpipe GL anchor (gl-raster --time, where it is built) timed like the other columns, and
# "not available" with its reason, not an error, where it is not built or fails. A second or
# less each; no wall-clock figure is asserted.
set(bench_kinds ok bad_options anchor_unavailable)
if(TARGET gl-raster)
  list(APPEND bench_kinds anchor)
endif()
foreach(kind ${bench_kinds})
  add_test(NAME bench.${kind}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_bench.py $<TARGET_FILE:raster>
            ${CMAKE_CURRENT_SOURCE_DIR}/bench/tiny.json ${PROJECT_BINARY_DIR}/bench-${kind} ${kind})
  set_tests_properties(bench.${kind} PROPERTIES TIMEOUT 120 LABELS bench)
endforeach()
set_tests_properties(bench.ok PROPERTIES LABELS "bench;gpu")
# Not run is a result: a frame beyond fixed16's guard band, every backend; the study finishes.
add_test(NAME study.not_run_is_a_result
  COMMAND sh -c "\"$0\" study --set \"$1\" --numeric fixed8,fixed16 --frames 1 --out \"$2\" && \"$3\" \"$4\" \"$2/study.json\""
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_SOURCE_DIR}/study/beyond_band.json ${PROJECT_BINARY_DIR}/study-beyond-band
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/check_not_run.py)
set_tests_properties(study.not_run_is_a_result PROPERTIES ENVIRONMENT "RASTER_VALIDATION=1" TIMEOUT 300 LABELS gpu)
add_test(NAME study.schema_valid
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/validate_schema.py ${PROJECT_SOURCE_DIR}/docs/study.schema.json ${RASTER_STUDY_DIR}/study.json)
set_tests_properties(study.schema_valid PROPERTIES FIXTURES_REQUIRED study_ci)
add_executable(test_study test_study.cpp)
target_link_libraries(test_study PRIVATE raster_compare GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED study_ci ENVIRONMENT "RASTER_STUDY_DIR=${RASTER_STUDY_DIR}")

# raster compare's outputs for CI systems (docs/compare.md): the small set's shards merged equal
# its whole run, the JUnit files agree with report.json, and the merged index.html works in
# headless Chromium (skipped, exit 77, only where there is no chromium).
set(RASTER_SMALL_SET ${CMAKE_CURRENT_SOURCE_DIR}/data/small_set.json)
add_test(NAME compare.shards_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare/test_shards.sh $<TARGET_FILE:raster> ${RASTER_SMALL_SET}
          ${CMAKE_CURRENT_BINARY_DIR}/compare_shards ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare)
set_tests_properties(compare.shards_merge PROPERTIES FIXTURES_SETUP compare_shards TIMEOUT 300)
add_test(NAME compare.html_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare/test_html.sh ${CMAKE_CURRENT_BINARY_DIR}/compare_shards/merged
          ${CMAKE_CURRENT_BINARY_DIR}/compare_html)
set_tests_properties(compare.html_chromium PROPERTIES FIXTURES_REQUIRED compare_shards SKIP_RETURN_CODE 77 TIMEOUT 180)

# `cmake --install` into a temporary prefix; the installed raster renders, compares and views
# from another folder (tests/install/test_install.sh).
add_test(NAME install.run_from_prefix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_test ${RASTER_SMALL_SET})
set_tests_properties(install.run_from_prefix PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb LABELS gpu)

# raster view: the pure key/state/title/animation logic, and the window itself under Xvfb.
add_executable(test_viewer_state test_viewer_state.cpp test_letterbox.cpp)
target_link_libraries(test_viewer_state PRIVATE raster_view_logic raster_gpu GTest::gtest_main)
target_compile_definitions(test_viewer_state PRIVATE RASTER_ASSET_DIR="${RASTER_ASSET_DIR}")
gtest_discover_tests(test_viewer_state DISCOVERY_TIMEOUT 60)
# Without a display the viewer says so, suggests `raster render`, and exits with status 2.
add_test(NAME view.no_display_exits_2
  COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" view --size 64x36 >/dev/null 2>\"$1\"; s=$?; cat \"$1\"; test $s -eq 2 && grep -q 'raster render' \"$1\""
          $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/view_no_display.txt)
# The window test (tests/view/test_view.sh) needs xvfb-run, xdotool and ImageMagick
# (scripts/packages.txt); missing, it fails and says what to install rather than skipping.
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
find_program(IMAGEMAGICK_IMPORT import)
if(XVFB_RUN AND XDOTOOL AND IMAGEMAGICK_IMPORT)
  add_test(NAME view.window
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view.sh
            $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/view_window)
  # Frame after frame in the window: with the rotation stopped, the frame S saves in each mode W
  # reaches equals `raster render` of that mode at the state line's angle, on every backend.
  # Under the sanitizers vk-raster only, whose bug it was, and against --mode all's frames only
  # (the release build's run checks those against single renders).
  set(frames_backends "cpu gpu vk-raster")
  set(frames_singles 1)
  if(RASTER_SANITIZE)
    set(frames_backends vk-raster)
    set(frames_singles 0)
  endif()
  add_test(NAME view.frames_equal_render
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_frames.sh
            $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/view_frames ${RASTER_SHARED_ASSET_DIR} ${frames_backends})
  set_tests_properties(view.frames_equal_render PROPERTIES TIMEOUT 300 LABELS "view;gpu" RESOURCE_LOCK xvfb
    ENVIRONMENT RASTER_FRAMES_SINGLE_RENDERS=${frames_singles})
  # A display but no Vulkan driver: a clear message and status 2, not a crash.
  add_test(NAME view.no_driver_exits_2
    COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" sh -c "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json \"$0\" view --size 64x36 --frames 3 2>\"$1\"; s=$?; cat \"$1\"; test $s -eq 2 && grep -q 'raster render' \"$1\""
            $<TARGET_FILE:raster> ${CMAKE_CURRENT_BINARY_DIR}/view_no_driver.txt)
else()
  add_test(NAME view.window COMMAND sh -c "echo 'view.window needs xvfb-run, xdotool and ImageMagick: run ./scripts/setup'; exit 1")
endif()
# xvfb-run -a picks a free display number racily: the two Xvfb tests never run at once.
set_tests_properties(view.window PROPERTIES TIMEOUT 120 LABELS view RESOURCE_LOCK xvfb)
if(TEST view.no_driver_exits_2)
  set_tests_properties(view.no_driver_exits_2 PROPERTIES TIMEOUT 60 RESOURCE_LOCK xvfb)
endif()
