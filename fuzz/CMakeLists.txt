# One fuzz target per parser: OBJ, .tex, PNG, scene file, scene-set file (docs/decisions.md,
# "Fuzzing"). In every build with tests, a replay executable per target that ctest runs over its
# seeds (the project's assets) and over regressions/<target>/ (inputs that once crashed it); with
# RASTER_FUZZ (clang, the `fuzz` preset, scripts/fuzz) the libFuzzer binaries themselves.
set(RASTER_FUZZ_TARGETS obj tex png scene scene_set)
set(seeds_obj ${RASTER_ASSET_DIR}/meshes ${RASTER_ASSET_DIR}/meshes/stiff)
set(seeds_tex ${RASTER_ASSET_DIR}/textures)
set(seeds_png ${RASTER_ASSET_DIR}/textures ${RASTER_ASSET_DIR}/textures/stiff)
set(seeds_scene ${RASTER_ASSET_DIR}/scenes ${RASTER_ASSET_DIR}/scenes/stiff ${RASTER_ASSET_DIR}/scenes/study)
set(seeds_scene_set ${RASTER_ASSET_DIR}/scenes/sets)
set(fuzzers)
foreach(t IN LISTS RASTER_FUZZ_TARGETS)
  if(RASTER_FUZZ)
    # The parsers only: raster_scene, and of compare/ the scene-set reader (the rest of
    # raster_compare, reports and images, is most of the fuzz build's compile time).
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE raster_scene PkgConfig::STB)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    list(APPEND fuzzers fuzz_${t})
  elseif(BUILD_TESTING)
    add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${t}_replay PRIVATE raster_compare)
    set(inputs ${seeds_${t}})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    endif()
    add_test(NAME fuzz.replay_${t} COMMAND fuzz_${t}_replay ${inputs})
  endif()
  # For scripts/fuzz: where this target's seeds are.
  string(REPLACE ";" " " seed_list "${seeds_${t}}")
  file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/seeds.txt.new "${t} ${seed_list}\n")
endforeach()
file(RENAME ${CMAKE_CURRENT_BINARY_DIR}/seeds.txt.new ${CMAKE_CURRENT_BINARY_DIR}/seeds.txt)
if(RASTER_FUZZ)
  target_sources(fuzz_png PRIVATE stb_image_impl.cpp)
  target_sources(fuzz_scene_set PRIVATE ${PROJECT_SOURCE_DIR}/compare/scene_set.cpp)
  target_include_directories(fuzz_scene_set PRIVATE ${PROJECT_SOURCE_DIR}/compare ${PROJECT_SOURCE_DIR}/frame)
  target_link_libraries(fuzz_scene_set PRIVATE nlohmann_json::nlohmann_json)
  # Third-party code: no warnings, and no UBSan nonnull-attribute check, since stb_image's
  # stbi__getn calls memcpy(NULL, p, 0) for an empty IDAT chunk (harmless; found by fuzz_png,
  # fuzz/regressions/png/empty_idat_memcpy_null.png). Every other check stays on.
  set_source_files_properties(stb_image_impl.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=nonnull-attribute")
  add_custom_target(fuzz_targets DEPENDS ${fuzzers})
endif()
