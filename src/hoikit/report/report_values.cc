#include "hoikit/report/report_values.h"

#include <cmath>

namespace hoikit {

nlohmann::json JsonNumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json RowMajorJson(const Eigen::Matrix4d& m) {
  nlohmann::json list = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) list.push_back(m(r, k));
  }
  return list;
}

std::string JoinShortened(const std::vector<std::string>& items, std::size_t max_items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) {
    out += (i ? ", " : "") + items[i];
  }
  if (items.size() > max_items) {
    out += ", ... (" + std::to_string(items.size()) + " in all)";
  }
  return out;
}

std::string StepList(const std::vector<int>& steps) {
  std::string s;
  for (int step : steps) s += (s.empty() ? "" : " ") + std::to_string(step);
  return s.empty() ? "-" : s;
}

nlohmann::json JsonVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace hoikit
