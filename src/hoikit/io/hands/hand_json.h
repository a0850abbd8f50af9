// JSON arrays of numbers in the hand formats (hand fit, mesh truth): written as plain
// arrays, read through io/base/json_value.h so that a wrong type or size is
// Error(kBadInput) naming the file, line and key path ("hands[0].shape[3]").
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hoikit/core/error.h"

namespace hoikit {

// [v0, v1, ...].
nlohmann::json JsonNumbers(const Eigen::VectorXd& values);

// An array of finite numbers, of `size` elements unless size < 0.
Eigen::VectorXd ReadJsonNumbers(const nlohmann::json& value, const ErrorLocation& where,
                                long size = -1);
// [x, y, z], finite.
Eigen::Vector3d ReadJsonVector3(const nlohmann::json& value, const ErrorLocation& where);

}  // namespace hoikit
