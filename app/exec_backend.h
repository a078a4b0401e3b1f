// The external backend, `exec:COMMAND` (docs/external.md): for each case the oracle writes a
// case file, a scene file and a triangle file, runs COMMAND CASE_JSON OUT_DIR (no shell) and
// reads back what it wrote. A case it fails is that case's failure, with the reason; the run
// goes on.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "diff.h"
#include "frame_result.h"

namespace ro {

// The command line split into words as a shell splits them (blanks separate; '...', "..." and
// backslash quote), without expansions. Throws InputError naming `where` for an unterminated
// quote or an empty command.
std::vector<std::string> split_command_line(const std::string& where, const std::string& line);

struct ExecOutcome {
  std::optional<FrameData> frame;  // absent when the case failed
  std::string failure;             // why, with the command's last stderr lines
  double ms = 0.0;                 // the command's wall time
  // What the adapter declared in OUT_DIR/info.json for the verdicts (docs/external.md); absent:
  // the contract's 8 subpixel and 8 sub-texel bits.
  std::optional<int> subpixel_bits, subtexel_bits;
};

class ExecBackend {
 public:
  // `spec` is "exec:COMMAND"; `timeout_s` the most a case may take (--exec-timeout).
  ExecBackend(const std::string& spec, double timeout_s);
  const std::string& spec() const { return spec_; }
  // Writes the case under `dir` (emptied first) and runs the command there. Throws InputError
  // (exit 2) when the command cannot be started at all; every other problem is the outcome's failure.
  ExecOutcome run(const LoadedScene& scene, Mode mode, float angle_deg, const std::string& numeric,
                  const std::string& case_name, const std::filesystem::path& dir) const;

 private:
  std::string spec_;
  std::vector<std::string> argv_;
  double timeout_s_;
};

bool is_exec_backend(const std::string& spec);
// A comma-separated backend list split at the commas outside quotes (an exec: command may
// quote one), empty items dropped.
std::vector<std::string> split_backend_list(const std::string& list);

}  // namespace ro
