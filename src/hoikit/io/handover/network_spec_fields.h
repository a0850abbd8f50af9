// What the model-spec files of users' networks share (keypoint_network_spec_json.h,
// hand_network_spec_json.h): only known keys, the "input" block (width, height,
// channels, mean, std) and one-of-two string values, each error naming the file and
// the key.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

// Error(kBadInput) naming the first key of `object` that is not in `known`.
void OnlyKnownKeys(const nlohmann::json& object, const std::set<std::string>& known,
                   const ErrorLocation& where);

// Three finite numbers.
std::array<double, 3> JsonTriple(const nlohmann::json& value, const ErrorLocation& where);

// `value` is the string `a` or `b`; returns it.
std::string JsonOneOf(const nlohmann::json& value, const ErrorLocation& where,
                      const std::string& a, const std::string& b);

struct NetworkInputFields {
  int width = 0, height = 0;  // pixels, required
  bool bgr = false;           // "channels": "rgb" (default) or "bgr"
  std::array<double, 3> mean = {0.0, 0.0, 0.0};
  std::array<double, 3> std = {255.0, 255.0, 255.0};  // each > 0
};

// The common keys of the "input" object `in` at `where` (the caller checks the keys).
NetworkInputFields ReadNetworkInputFields(const nlohmann::json& in,
                                          const ErrorLocation& where);

}  // namespace hoikit
