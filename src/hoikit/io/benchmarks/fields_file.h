// hoikit's interaction-field JSON:
// {"frames": [{"frame": 0, "fields": {"rt": [d, ...], "tr": [...], ...}}, ...]},
// distances in metres, one list per field F^{a->b} named "ab" (seed 003 §A: r, l, t, o
// for right hand, left hand, tool, target object).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace hoikit {

struct FieldFrame {
  int frame = 0;
  std::map<std::string, Eigen::VectorXd> fields;
};

std::vector<FieldFrame> ReadFieldsJson(const std::string& path);

}  // namespace hoikit
