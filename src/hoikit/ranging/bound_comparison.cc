#include "hoikit/ranging/bound_comparison.h"

#include <cmath>
#include <numeric>

#include "hoikit/core/median.h"

namespace hoikit {

double BoundCell::Mre() const { return frames > 0 ? sum_rel / frames : 0.0; }

double BoundCell::MreStdError() const {
  if (frames < 2) return 0.0;
  const double mean = Mre();
  const double var = std::max(0.0, (sum_rel2 - frames * mean * mean) / (frames - 1));
  return std::sqrt(var / frames);
}

double BoundCell::LimitMean() const {
  if (limit.empty()) return 0.0;
  return std::accumulate(limit.begin(), limit.end(), 0.0) / limit.size();
}

double BoundCell::LimitMedian() const { return Median(limit); }

double BoundCell::Ratio() const {
  const double l = LimitMean();
  return l > 0 ? Mre() / l : 0.0;
}

std::vector<std::string> CellKeys(const FrameCondition& c) {
  const std::string env = c.environment == Environment::kIndoor ? "indoor" : "outdoor";
  const std::string occ = c.occluded ? "occlusion" : "no_occlusion";
  const std::string cm = std::to_string(c.distance_cm) + "cm";
  return {"all", env, occ, env + "+" + occ, cm, cm + "/" + env, cm + "/" + occ};
}

void BoundTable::Add(const std::string& model, const FrameCondition& c, double rel_error,
                     std::optional<double> limit) {
  auto& cells = models_[model];
  for (const std::string& key : CellKeys(c)) {
    BoundCell& cell = cells[key];
    if (!limit) {
      ++cell.without_limit;
      continue;
    }
    ++cell.frames;
    cell.sum_rel += rel_error;
    cell.sum_rel2 += rel_error * rel_error;
    cell.limit.push_back(*limit);
  }
}

const BoundCell* BoundTable::Find(const std::string& model,
                                  const std::string& cell) const {
  const auto m = models_.find(model);
  if (m == models_.end()) return nullptr;
  const auto it = m->second.find(cell);
  return it == m->second.end() ? nullptr : &it->second;
}

std::vector<std::string> BoundTable::BeatenCells(const std::string& model,
                                                 double sigmas) const {
  std::vector<std::string> out;
  const auto m = models_.find(model);
  if (m == models_.end()) return out;
  for (const auto& [key, cell] : m->second) {
    if (cell.frames >= 2 && cell.Mre() < cell.LimitMean() - sigmas * cell.MreStdError())
      out.push_back(key);
  }
  return out;
}

}  // namespace hoikit
