// `raster compare --merge DIR...`: the report folders of a sharded run (--shard K/N) joined
// into one run, its cases in the whole set's order and their files copied into the output.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "report.h"

namespace ro {

// Throws InputError when a folder holds no finished report, when the reports are of different
// runs (backends, scene set, thresholds, shard count), or when a shard is missing or repeated.
RunReport merge_report_folders(const std::vector<std::string>& folders, const std::filesystem::path& out);

}  // namespace ro
