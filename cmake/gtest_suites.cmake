# One ctest test per GoogleTest *suite* of an executable (ctest name PREFIX.SUITE, running
# EXE --gtest_filter=SUITE.*), listed after each build from EXE --gtest_list_tests, as
# gtest_discover_tests lists one per test. For the GPU tests: each process opens a Vulkan device
# and compiles its pipelines (1 s in the release build, 3 s under ASan on lavapipe), so a
# process per test spent most of the GPU tests' time there (docs/decisions.md, "Test time").
# A new test or suite is picked up at the next build, as with gtest_discover_tests.
#   raster_gtest_suites(TARGET PREFIX [HEAVY suite ...] PROPERTIES prop value ...)
# HEAVY suites get a high COST, so that `ctest -j` starts them first (without a cost file from an
# earlier run, as in CI, it would start them in listing order, last, and wait for them alone).
function(raster_gtest_suites target prefix)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "HEAVY;PROPERTIES")
  string(REPLACE ";" "," heavy "${arg_HEAVY}")
  set(list_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake")
  set(props "")
  foreach(p IN LISTS arg_PROPERTIES)
    string(APPEND props " [==[${p}]==]")
  endforeach()
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${target}> -D PREFIX=${prefix} -D OUT=${list_file}
            "-D PROPS=${props}" "-D HEAVY=${heavy}" -P ${PROJECT_SOURCE_DIR}/cmake/gtest_suites_list.cmake
    VERBATIM)
  if(NOT EXISTS ${list_file})  # until the first build: one test that says so
    file(WRITE ${list_file} "add_test([==[${prefix}.${target}_not_built]==] ${CMAKE_COMMAND} -E false)\n")
  endif()
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${list_file})
endfunction()
