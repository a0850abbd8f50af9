// Mean relative error (seed 000 Eq. 25) of distance estimates against the truth, per
// model, per true distance and per condition, in the layout of Tables 2-4.
//
// Eq. 25 averages |pd - rd| / rd over the frames of one position; hoikit averages over
// all frames of a cell (distance × condition), so every frame weighs the same. A frame
// for which a model gave no distance is not in its MRE but in its coverage.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace hoikit {

enum class Environment { kIndoor, kOutdoor };

struct FrameCondition {
  int distance_cm = 0;  // true distance, rounded to cm (the table's row)
  Environment environment = Environment::kIndoor;
  bool occluded = false;
};

struct MreCell {
  double sum_rel = 0.0;       // Σ |pd - rd| / rd
  double sum_measured = 0.0;  // Σ pd, metres
  int frames = 0;             // frames with an estimate
  int missing = 0;            // frames without
  double Mre() const { return frames > 0 ? sum_rel / frames : 0.0; }
  double MeanMeasured() const { return frames > 0 ? sum_measured / frames : 0.0; }
  void Add(const MreCell& other);
};

// Condition columns of Tables 2-4.
inline constexpr const char* kConditionNames[4] = {"indoor", "outdoor", "no_occlusion",
                                                   "occlusion"};

struct ModelErrors {
  MreCell all;
  std::map<int, MreCell> by_distance;  // key: cm
  std::map<std::string, MreCell>
      by_condition;  // kConditionNames and "indoor+occlusion" etc.
  std::map<int, std::map<std::string, MreCell>> by_cell;  // cm × condition
};

class MreTable {
 public:
  // An estimate `measured` (metres) of a frame whose true distance is `truth`.
  void AddEstimate(const std::string& model, const FrameCondition& c, double measured,
                   double truth);
  // A frame for which `model` gave no estimate.
  void AddMissing(const std::string& model, const FrameCondition& c);
  // A per-frame expected relative error (the physical limit row).
  void AddExpected(const std::string& model, const FrameCondition& c,
                   double relative_error);

  const std::map<std::string, ModelErrors>& models() const { return models_; }
  const ModelErrors* Find(const std::string& model) const;

 private:
  void Add(const std::string& model, const FrameCondition& c, const MreCell& cell);
  std::map<std::string, ModelErrors> models_;
};

}  // namespace hoikit
