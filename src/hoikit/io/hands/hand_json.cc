#include "hoikit/io/hands/hand_json.h"

#include "hoikit/io/base/json_value.h"

namespace hoikit {

using nlohmann::json;

json JsonNumbers(const Eigen::VectorXd& values) {
  json out = json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) out.push_back(values(i));
  return out;
}

Eigen::VectorXd ReadJsonNumbers(const json& value, const ErrorLocation& where,
                                long size) {
  JsonArray(value, where, size);
  Eigen::VectorXd out(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = JsonDouble(value[i], JsonIndex(where, i));
  }
  return out;
}

Eigen::Vector3d ReadJsonVector3(const json& value, const ErrorLocation& where) {
  return ReadJsonNumbers(value, where, 3);
}

}  // namespace hoikit
