cmake_minimum_required(VERSION 3.25)
project(raster_oracle LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RASTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Warnings as errors are for the developers' presets and CI (they set it ON); a user's build with
# another compiler or version must not fail on a warning that compiler invents.
option(RASTER_WERROR "Treat compiler warnings as errors" OFF)

# -ffp-contract=off is part of the numeric contract (no fused multiply-add, so float results
# match the GPU's `precise` arithmetic bit for bit).
add_compile_options(-Wall -Wextra)
if(RASTER_WERROR)
  add_compile_options(-Werror)
endif()
add_compile_options(-ffp-contract=off)
if(RASTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(RASTER_SANITIZED)  # the tests' sanitizer scale (tests/test_support.h)
endif()
# The libFuzzer targets of fuzz/ (scripts/fuzz, the `fuzz` preset): clang only; every library is
# built with coverage instrumentation and ASan + UBSan, so a fault anywhere in a parser is found.
option(RASTER_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(RASTER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RASTER_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)  # exact rationals: the study's ground truth

# Where the project's own assets and the shared test assets live (overridable at run time by
# RASTER_ASSETS and RASTER_SHARED_ASSETS).
set(RASTER_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
include(cmake/shared_assets.cmake)

# Install layout: bin/raster, share/raster-oracle/{assets,spirv}. The binary finds its data
# relative to itself (scene/install_dirs.h), so the prefix can be anything and moved.
include(GNUInstallDirs)
set(RASTER_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/raster-oracle")
file(RELATIVE_PATH RASTER_INSTALL_DATA_REL "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/raster-oracle")

add_subdirectory(scene)
add_subdirectory(frame)
add_subdirectory(cpu)
add_subdirectory(gpu)
add_subdirectory(vk_raster)
add_subdirectory(compare)
add_subdirectory(app)
add_subdirectory(assets)
add_subdirectory(examples)  # external rasterizers for exec: backends (docs/external.md)
# Unity builds where files share heavy headers (CLI11 in every command, nlohmann-json in the
# scene and compare files): the project's build time on 2 cores halves (docs/decisions.md,
# "Build time"). gpu/ and the GPU tests stay file by file (their anonymous namespaces reuse names).
set_target_properties(raster raster_compare raster_scene raster_cpu raster_frame raster_view_logic raster_vk_raster
                      PROPERTIES UNITY_BUILD ON)
include(CTest)
add_subdirectory(fuzz)

install(TARGETS raster RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
get_property(RASTER_SPIRV_FILES GLOBAL PROPERTY RASTER_SPIRV_FILES)
install(FILES ${RASTER_SPIRV_FILES} DESTINATION ${RASTER_INSTALL_DATA_DIR}/spirv)
install(DIRECTORY assets/ DESTINATION ${RASTER_INSTALL_DATA_DIR}/assets
        PATTERN "*.cpp" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)

if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(tests/gpu)
endif()
# The sanitizer build compiles at -O0 (the asan preset), except the code its tests spend their
# time in, at -O1: the reference rasterizer, the frame, images and compare, and the tests' own
# sweeps (docs/decisions.md, "Test time": the whole build at -O1 took twice as long to compile,
# at -O0 everywhere the tests ran 3.6 times as long).
if(RASTER_SANITIZE)
  set(hot raster_cpu raster_frame raster_scene raster_compare)
  if(BUILD_TESTING)
    list(APPEND hot raster_tests raster_gpu_tests)
  endif()
  set_property(TARGET ${hot} APPEND PROPERTY COMPILE_OPTIONS -O1)
endif()

option(RASTER_BENCH "Build the benchmarks in bench/" ON)
if(RASTER_BENCH)
  add_subdirectory(bench)
endif()
