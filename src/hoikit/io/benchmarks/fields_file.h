// hoikit's interaction-field JSON:
// {"frames": [{"frame": 0, "fields": {"rt": [d, ...], "tr": [...], ...}}, ...]},
// distances in metres, one list per field F^{a->b} named "ab" (seed 003 §A: r, l, t, o
// for right hand, left hand, tool, target object).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hoikit {

struct FieldFrame {
  int frame = 0;
  std::map<std::string, Eigen::VectorXd> fields;
};

std::vector<FieldFrame> ReadFieldsJson(const std::string& path);

// Writes atomically, each distance with the shortest text that reads back exactly
// (ReadFieldsJson gives back the same values). A non-finite distance is written as
// null (read back as NaN: a failed frame to `hoikit eval fields`).
void WriteFieldsJson(const std::filesystem::path& path, const std::vector<FieldFrame>& frames);

}  // namespace hoikit
