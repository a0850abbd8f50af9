// The on-disk form of a `hoikit simulate hands-mono` session (docs/formats.md
// "Hands-mono session"), written by the simulate command and read by `hoikit range
// eval`:
//   DIR/session.json                 what is where, camera pose, calibration distance
//   DIR/camera.yaml                  intrinsics (OpenCV FileStorage, DESIGN.md)
//   DIR/keypoints/test.jsonl         keypoint JSON lines (DESIGN.md "Keypoints")
//   DIR/keypoints/fit.jsonl          SNN fit frames
//   DIR/keypoints/calibration_sK.jsonl   Algorithm 1 sequence of subject K
//   DIR/ground_truth/*.jsonl         one truth object per keypoint line, same order
#pragma once

#include <filesystem>

#include "hoikit/ranging/session_evaluation.h"
#include "hoikit/sim/hands_mono.h"

namespace hoikit::cli {

void WriteHandsMonoSession(const std::filesystem::path& dir,
                           const HandsMonoSession& session,
                           const HandsMonoOptions& options);

// Reads a session folder into a labelled data set. Errors name the file and line.
RangingDataset ReadHandsMonoDataset(const std::filesystem::path& dir);

}  // namespace hoikit::cli
