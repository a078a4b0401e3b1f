# The shared test assets (../shared/assets, DESIGN.md): beside this checkout, else beside the
# local repository it was cloned from, so a clean clone made elsewhere for a fresh build still
# finds them. -DRASTER_SHARED_ASSET_DIR=... at configure time or RASTER_SHARED_ASSETS at run
# time overrides. Not found: a warning here, and the tests that need them fail saying where
# they looked (never a silent skip).
if(NOT DEFINED RASTER_SHARED_ASSET_DIR)
  set(candidates "${CMAKE_CURRENT_SOURCE_DIR}/../shared/assets")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_CURRENT_SOURCE_DIR} config --get remote.origin.url
                    OUTPUT_VARIABLE origin OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    string(REGEX REPLACE "^file://" "" origin "${origin}")
    if(IS_ABSOLUTE "${origin}" AND IS_DIRECTORY "${origin}")
      list(APPEND candidates "${origin}/../shared/assets")
    endif()
  endif()
  list(GET candidates 0 found)
  foreach(candidate IN LISTS candidates)
    if(IS_DIRECTORY "${candidate}/meshes")
      set(found "${candidate}")
      break()
    endif()
  endforeach()
  get_filename_component(found "${found}" ABSOLUTE)
  set(RASTER_SHARED_ASSET_DIR "${found}" CACHE PATH "The shared test assets (meshes/, textures/)")
endif()
if(NOT IS_DIRECTORY "${RASTER_SHARED_ASSET_DIR}/meshes")
  message(WARNING "Shared test assets not found at ${RASTER_SHARED_ASSET_DIR}: the tests that use "
                  "../shared/assets will fail. Pass -DRASTER_SHARED_ASSET_DIR=... or set RASTER_SHARED_ASSETS.")
endif()
message(STATUS "Shared test assets: ${RASTER_SHARED_ASSET_DIR}")
