// BOP's dataset layout around the files of bop_files.h:
//   <split>/<scene>/scene_gt.json   a scene's ground truth; the scene id is the folder's
//                                   name when it is all digits (000048 -> 48)
//   <models>/obj_NNNNNN.ply         an object's model (ply_reader.h), id NNNNNN
//   <models>/models_info.json       diameters and symmetries (optional)
// Millimetres are converted to metres when `mm_to_m`.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "hoikit/metrics/object_eval.h"

namespace hoikit {

// `gt` is one scene_gt.json (its scene id `scene_id` when >= 0, else its folder's name
// when all digits, else 0) or a folder holding scene_gt.json files at any depth (each
// with its folder's scene id). Throws Error(kBadInput) when a folder has no instance.
std::vector<PoseRecord> ReadBopGroundTruth(const std::filesystem::path& gt, int scene_id,
                                           bool mm_to_m);

// The models of the objects in `needed` (others are not read), with the diameter and
// symmetry of models_info.json when present. Throws Error(kBadInput) when `dir` is not
// a folder.
std::map<int, ObjectModel> ReadBopModels(const std::filesystem::path& dir, bool mm_to_m,
                                         const std::set<int>& needed);

}  // namespace hoikit
