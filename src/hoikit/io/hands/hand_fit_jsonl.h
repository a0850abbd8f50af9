// The output of `hoikit hands fit` (docs/formats.md "Hand fit"): hands/hand_fit.jsonl,
// one line per synchronised row with at least one fitted hand, rig frame, metres,
// radians:
//   {"frame": 12, "camera": "cam00", "t": 0.400, "hands": [{"side": "right",
//    "pose_space": {"pca_components": 0, "flat_hand_mean": false},
//    "shape": [10 betas], "global_rotation": [3], "hand_pose": [45 or C],
//    "translation": [3], "keypoints": [[x, y, z] x 21],
//    "residuals": {"observations": 250, "reprojection_px": 1.9, "keypoints3d": 21,
//                  "keypoint3d_mm": 3.1, "penetration_mm": 0.0,
//                  "contact_vertices": 0}}]}
// "frame" and "t" are those of hands/keypoints3d.jsonl: the frame number of "camera"
// (the sync reference) and the reference clock ("camera" is optional when read, so
// files of older versions load; `hoikit eval hand --format hand-fit` needs it). The parameters are the model's (hand/mesh_skinning.h: smplx's
// global_orient, hand_pose, betas, transl); keypoints in hoikit's order. A frame that
// was not fitted (too few views) has no entry: nothing is written with NaN.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/handfit/hand_fit.h"

namespace hoikit {

struct FittedHandRecord {
  HandSide side = HandSide::kRight;
  HandPoseSpace space;
  Eigen::VectorXd shape;
  FittedHandFrame fit;
};

struct FittedRow {
  std::int64_t frame = 0;
  std::string camera;  // whose frame number `frame` is; empty: not recorded
  double t = 0.0;
  std::vector<FittedHandRecord> hands;
};

std::string HandFitLine(const FittedRow& row);

// Writes the rows atomically (parent folders created).
void WriteHandFitJsonl(const std::filesystem::path& path,
                       const std::vector<FittedRow>& rows);

// Reads a file written by WriteHandFitJsonl; errors name the file, line and field.
std::vector<FittedRow> ReadHandFitJsonl(const std::filesystem::path& path);

}  // namespace hoikit
