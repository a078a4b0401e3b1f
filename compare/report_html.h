// The HTML page of a compare run: one file (inline CSS and script, no network) that opens from
// disk beside the run's images and the magnifier's probe.js files.
#pragma once
#include <string>

#include "report.h"

namespace ro {

// index.html for `report`: a header, a matrix of scenes x modes coloured by their worst class,
// the class legend, then one row per case, failures first
// (each group in the report's order), with reference | test | heatmap | mask thumbnails linking
// to the full images (the CaseReport paths, relative to the report folder) and the figures.
std::string index_html(const RunReport& report);

}  // namespace ro
