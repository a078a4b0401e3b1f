// report.json: the machine-readable result of a compare run (schema: docs/compare.md).
#pragma once
#include <string>

#include "report.h"

namespace ro {

inline constexpr const char* REPORT_SCHEMA = "raster-oracle/compare-report";
inline constexpr int REPORT_SCHEMA_VERSION = 1;

std::string report_json(const RunReport& report);

}  // namespace ro
