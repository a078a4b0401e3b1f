# External rasterizers for `raster compare --backends exec:...` (docs/external.md). Built with the
# project (add_subdirectory(examples)) or alone (cmake -S examples -B examples/build); binaries go
# to ${CMAKE_BINARY_DIR}/examples.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(raster_oracle_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  add_compile_options(-Wall -Wextra)
endif()

# --- gl-raster: Mesa's OpenGL (llvmpipe) through surfaceless EGL --------------------------------
# Optional: without EGL, desktop GL (glvnd's libOpenGL), nlohmann-json or stb it is skipped, so a
# build never fails for it. Debian: libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
# nlohmann-json3-dev libstb-dev.
find_package(OpenGL COMPONENTS OpenGL EGL)
find_package(nlohmann_json QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND AND NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
endif()
if(TARGET OpenGL::OpenGL AND TARGET OpenGL::EGL AND TARGET nlohmann_json::nlohmann_json AND TARGET PkgConfig::STB)
  add_executable(gl-raster gl-raster/gl_raster.cpp)
  target_link_libraries(gl-raster PRIVATE OpenGL::OpenGL OpenGL::EGL nlohmann_json::nlohmann_json PkgConfig::STB)
  target_compile_features(gl-raster PRIVATE cxx_std_20)
  set_target_properties(gl-raster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
else()
  message(STATUS "gl-raster skipped: needs EGL, OpenGL (glvnd libOpenGL), nlohmann-json and stb "
                 "(Debian: libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri nlohmann-json3-dev libstb-dev)")
endif()

# --- student-raster: a naive first rasterizer (float edge functions, stepped, no top-left rule) --
# Needs only nlohmann-json and stb (Debian: nlohmann-json3-dev libstb-dev); skipped without them.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json QUIET)
endif()
if(NOT TARGET PkgConfig::STB)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
  endif()
endif()
if(TARGET nlohmann_json::nlohmann_json AND TARGET PkgConfig::STB)
  add_executable(student-raster student-raster/student_raster.cpp)
  target_link_libraries(student-raster PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB m)
  target_compile_features(student-raster PRIVATE cxx_std_20)
  set_target_properties(student-raster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
else()
  message(STATUS "student-raster skipped: needs nlohmann-json and stb (Debian: nlohmann-json3-dev libstb-dev)")
endif()
