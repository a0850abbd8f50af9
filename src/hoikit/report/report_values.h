// Small pieces the reports share: JSON numbers that may be undefined, transforms as
// JSON lists, and lists of names shortened for one line of text.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hoikit {

// JSON has no NaN: a value that could not be computed is null.
nlohmann::json JsonNumberOrNull(double value);

// [x, y, z].
nlohmann::json JsonVector(const Eigen::Vector3d& v);

// A 4x4 matrix as a list of 16 numbers, row-major.
nlohmann::json RowMajorJson(const Eigen::Matrix4d& m);

// Step numbers separated by spaces, "-" for none.
std::string StepList(const std::vector<int>& steps);

// "a, b, c" with at most `max_items`, then ", ... (N in all)".
std::string JoinShortened(const std::vector<std::string>& items,
                          std::size_t max_items = 8);

}  // namespace hoikit
