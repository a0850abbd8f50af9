// A line of an input file that could not be read and was skipped, for the reports of
// forgiving line-by-line readers (keypoint JSON lines, imports from other tools).
#pragma once

#include <string>

namespace hoikit {

struct LineIssue {
  int line = 0;  // 1-based; 0 when the issue concerns no single line
  std::string message;
};

}  // namespace hoikit
