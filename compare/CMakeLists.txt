add_library(raster_compare STATIC
  classify.cpp
  frame_data.cpp
  scene_set.cpp
  report_json.cpp
  report_read.cpp
  report_junit.cpp
  pixel_probe.cpp
  images.cpp
  report_html.cpp
  study_report.cpp
  verdict_rules.cpp
  snap_cover.cpp
  attribute_bounds.cpp
  judge_fill.cpp
  judge_lines.cpp
  verdicts.cpp)
target_include_directories(raster_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raster_compare PUBLIC raster_frame PRIVATE nlohmann_json::nlohmann_json)
