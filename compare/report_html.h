// The HTML page of a compare run: one self-contained static file (inline CSS, no scripts, no
// external resources) that opens from disk beside the run's images.
#pragma once
#include <string>

#include "report.h"

namespace ro {

// index.html for `report`: a header, the class legend, then one row per case, failures first
// (each group in the report's order), with reference | test | heatmap | mask thumbnails linking
// to the full images (the CaseReport paths, relative to the report folder) and the figures.
std::string index_html(const RunReport& report);

}  // namespace ro
