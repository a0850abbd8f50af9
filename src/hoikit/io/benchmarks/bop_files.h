// Readers for BOP's object pose files. BOP's
// unit is the millimetre; `mm_to_m` converts translations, model points and diameters
// to metres (pass false for files already in metres).
// - Result CSV: header "scene_id,im_id,obj_id,score,R,t,time"; R is 9 row-major values
//   and t 3 values, separated by spaces.
// - scene_gt.json: {"im_id": [{"cam_R_m2c": [9], "cam_t_m2c": [3], "obj_id": n}, ...]}.
// - models_info.json: {"obj_id": {"diameter": d, "symmetries_discrete": [...],
//   "symmetries_continuous": [...]}}; an object with either symmetry list is
//   symmetric.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hoikit/metrics/object_eval.h"

namespace hoikit {

std::vector<PoseRecord> ReadBopResultsCsv(const std::string& path, bool mm_to_m);

// One scene's scene_gt.json, its records given `scene_id`.
std::vector<PoseRecord> ReadBopSceneGt(const std::string& path, int scene_id,
                                                bool mm_to_m);

struct BopModelInfo {
  double diameter = 0.0;  // metres when mm_to_m
  bool symmetric = false;
};
std::map<int, BopModelInfo> ReadBopModelsInfo(const std::string& path, bool mm_to_m);

}  // namespace hoikit
