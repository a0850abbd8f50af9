// The eval object stage (`hoikit eval object`): 6-DoF object pose metrics of BOP and
// YCB-Video (metrics/object_eval.h: ADD, ADD-S, their YCB-Video AUCs, < 2 cm,
// ADD(-S)-0.1D, rotation and translation errors) of a BOP result CSV against BOP
// ground truth and models (io/benchmarks/bop_dataset.h).
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "hoikit/metrics/object_eval.h"

namespace hoikit {

struct EvalObjectOptions {
  // Translations and models in millimetres (BOP); false: metres.
  bool millimetres = true;
  // The ids of the symmetric objects; nullopt: models_info.json's symmetries.
  std::optional<std::set<int>> symmetric;
  // The scene id of a single scene_gt.json (>= 0); nullopt: its folder's name.
  std::optional<int> scene_id;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct EvalObjectPaths {
  std::filesystem::path pred;    // BOP result CSV
  std::filesystem::path gt;      // a scene_gt.json or a folder of them
  std::filesystem::path models;  // obj_NNNNNN.ply and models_info.json
};

struct EvalObjectSummary {
  ObjectEvalSummary eval;  // failures and unknown objects included

  // One paragraph: instances, missing estimates, the AUCs, < 2 cm, ADD(-S)-0.1D and
  // the mean errors over every instance.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kBadInput) without estimates, or when a ground-truth object
// has no model.
EvalObjectSummary EvaluateObjectFiles(const EvalObjectPaths& paths,
                                      const EvalObjectOptions& options);

}  // namespace hoikit
