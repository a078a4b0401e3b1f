// Reading a report.json back (raster compare --merge): the inverse of report_json(), so a
// merged run's report.json, index.html and JUnit file are written by the same code as a run's.
#pragma once
#include <string>

#include "report.h"

namespace ro {

// Throws InputError naming the file for anything that is not a report of this schema version.
RunReport read_report_json(const std::string& path);

}  // namespace ro
