#include "compare_merge.h"

#include <algorithm>
#include <set>

#include "errors.h"
#include "report_json.h"
#include "report_read.h"

namespace ro {
namespace {

namespace fs = std::filesystem;

// What must agree between the shards of one run.
std::string run_identity(const RunReport& r) {
  RunReport empty = r;
  empty.cases.clear();
  empty.shard = {};
  return report_json(empty);
}

void copy_case_file(const fs::path& from_dir, const fs::path& out, const std::string& relative) {
  if (relative.empty()) return;
  const fs::path from = from_dir / relative, to = out / relative;
  if (!fs::is_regular_file(from)) input_error(from.string(), "missing (named by " + (from_dir / "report.json").string() + ")");
  fs::create_directories(to.parent_path());
  if (fs::exists(to) && fs::equivalent(from, to)) return;  // merging into one of the shard folders
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

RunReport merge_report_folders(const std::vector<std::string>& folders, const fs::path& out) {
  RunReport merged;
  std::set<int> shards;
  std::set<std::size_t> indices;
  for (size_t i = 0; i < folders.size(); ++i) {
    const fs::path dir = folders[i];
    const std::string file = (dir / "report.json").string();
    RunReport part = read_report_json(file);
    if (i == 0) {
      merged = part;
      merged.cases.clear();
    } else if (run_identity(part) != run_identity(merged) || part.shard.count != merged.shard.count) {
      input_error(file, "a different run from " + (fs::path(folders[0]) / "report.json").string() +
                            " (backends, scene set, thresholds or shard count differ)");
    }
    if (!shards.insert(part.shard.index).second)
      input_error(file, "shard " + std::to_string(part.shard.index) + "/" + std::to_string(part.shard.count) + " given twice");
    for (CaseReport& c : part.cases) {
      if (!indices.insert(c.index).second) input_error(file, "case " + c.name + " is in two of the reports");
      for (const std::string* f : {&c.reference_png, &c.test_png, &c.heatmap_png, &c.mask_png, &c.probe_js})
        copy_case_file(dir, out, *f);
      merged.cases.push_back(std::move(c));
    }
  }
  for (int k = 1; k <= merged.shard.count; ++k)
    if (!shards.count(k))
      input_error("--merge", "shard " + std::to_string(k) + "/" + std::to_string(merged.shard.count) + " is missing");
  std::sort(merged.cases.begin(), merged.cases.end(),
            [](const CaseReport& a, const CaseReport& b) { return a.index < b.index; });
  merged.shard = {};
  return merged;
}

}  // namespace ro
