// Every ranging model against the physical limit (ranging_bound.h) on exactly the
// frames that model ranged: per cell (all frames, a condition, a joint condition, a
// true distance, a distance × condition) the model's MRE (seed 000 Eq. 25) with its
// sampling error, and the mean and median of the per-frame limits of the same frames.
//
// Cell keys: "all"; "indoor", "outdoor", "no_occlusion", "occlusion"; the joint ones
// "indoor+occlusion" etc.; "40cm"; "40cm/indoor", "40cm/occlusion" etc.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/ranging/evaluation.h"

namespace hoikit {

struct BoundCell {
  int frames = 0;             // frames the model ranged that have a limit
  int without_limit = 0;      // frames the model ranged whose Fisher matrix is singular
  double sum_rel = 0.0;       // Σ |d̂ - d| / d over `frames`
  double sum_rel2 = 0.0;      // Σ (|d̂ - d| / d)²
  std::vector<double> limit;  // per-frame expected relative error of the limit
  double Mre() const;
  // Standard error of Mre() (sample standard deviation / sqrt(frames)); 0 below 2.
  double MreStdError() const;
  double LimitMean() const;
  double LimitMedian() const;
  double Ratio() const;  // Mre / LimitMean; 0 without frames
};

class BoundTable {
 public:
  // A frame `model` ranged with relative error `rel_error`; `limit` its per-frame
  // limit (nullopt when undefined).
  void Add(const std::string& model, const FrameCondition& c, double rel_error,
           std::optional<double> limit);
  const std::map<std::string, std::map<std::string, BoundCell>>& models() const {
    return models_;
  }
  const BoundCell* Find(const std::string& model, const std::string& cell) const;
  // The cells in which `model`'s MRE is below the limit's mean by more than `sigmas`
  // standard errors of that MRE (a lower bound cannot be beaten beyond sampling error).
  std::vector<std::string> BeatenCells(const std::string& model, double sigmas) const;

 private:
  std::map<std::string, std::map<std::string, BoundCell>> models_;
};

// The keys of every cell a frame of condition `c` belongs to.
std::vector<std::string> CellKeys(const FrameCondition& c);

}  // namespace hoikit
