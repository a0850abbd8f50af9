#include "hoikit/ranging/evaluation.h"

#include <cmath>

namespace hoikit {

void MreCell::Add(const MreCell& other) {
  sum_rel += other.sum_rel;
  sum_measured += other.sum_measured;
  frames += other.frames;
  missing += other.missing;
}

void MreTable::Add(const std::string& model, const FrameCondition& c,
                   const MreCell& cell) {
  ModelErrors& m = models_[model];
  m.all.Add(cell);
  m.by_distance[c.distance_cm].Add(cell);
  const std::string env = c.environment == Environment::kIndoor ? "indoor" : "outdoor";
  const std::string occ = c.occluded ? "occlusion" : "no_occlusion";
  m.by_condition[env].Add(cell);
  m.by_condition[occ].Add(cell);
  m.by_condition[env + "+" + occ].Add(cell);  // the joint cells, e.g. indoor+occlusion
  m.by_cell[c.distance_cm][env].Add(cell);
  m.by_cell[c.distance_cm][occ].Add(cell);
}

void MreTable::AddEstimate(const std::string& model, const FrameCondition& c,
                           double measured, double truth) {
  MreCell cell;
  cell.sum_rel = std::abs(measured - truth) / truth;  // Eq. 25
  cell.sum_measured = measured;
  cell.frames = 1;
  Add(model, c, cell);
}

void MreTable::AddMissing(const std::string& model, const FrameCondition& c) {
  MreCell cell;
  cell.missing = 1;
  Add(model, c, cell);
}

void MreTable::AddExpected(const std::string& model, const FrameCondition& c,
                           double relative_error) {
  MreCell cell;
  cell.sum_rel = relative_error;
  cell.frames = 1;
  Add(model, c, cell);
}

const ModelErrors* MreTable::Find(const std::string& model) const {
  const auto it = models_.find(model);
  return it == models_.end() ? nullptr : &it->second;
}

}  // namespace hoikit
