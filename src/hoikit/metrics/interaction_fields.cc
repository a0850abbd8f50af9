#include "hoikit/metrics/interaction_fields.h"

#include <algorithm>
#include <memory>

#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {

std::map<std::string, Eigen::VectorXd> ComputeInteractionFields(
    const std::map<char, Eigen::Matrix3Xd>& posed_vertices, double clamp) {
  std::map<char, std::unique_ptr<PointIndex>> trees;
  std::map<std::string, Eigen::VectorXd> fields;
  for (const auto& [from, to] : kInteractionFieldPairs) {
    const auto a = posed_vertices.find(from);
    const auto b = posed_vertices.find(to);
    if (a == posed_vertices.end() || b == posed_vertices.end()) continue;
    std::unique_ptr<PointIndex>& tree = trees[to];
    if (!tree) tree = std::make_unique<PointIndex>(b->second);
    Eigen::VectorXd field = tree->NearestDistances(a->second);
    for (Eigen::Index i = 0; i < field.size(); ++i) field[i] = std::min(field[i], clamp);
    fields[std::string{from, to}] = std::move(field);
  }
  return fields;
}

}  // namespace hoikit
