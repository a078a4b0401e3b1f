// JUnit XML of a compare run, for CI test reporters (GitLab, GitHub Actions reporters, Jenkins):
// one <testcase> per case (classname: the scene set and scene, name: scene/mode/angle), with a
// <failure> whose message gives the class counts when the case is over its thresholds.
#pragma once
#include <string>

#include "report.h"

namespace ro {

std::string report_junit(const RunReport& report);

}  // namespace ro
