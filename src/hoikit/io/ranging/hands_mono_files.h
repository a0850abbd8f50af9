// A hands-mono session folder (docs/formats.md "Hands-mono session"), written by
// `hoikit simulate hands-mono` and read by `hoikit range eval`:
//
//   DIR/session.json                 what is where: {"format": "hoikit-hands-mono",
//                                    "version": 1, "seed", "camera": "camera.yaml",
//                                    "device_orientation": {"convention", "yaw_rad",
//                                    "pitch_rad", "roll_rad"} (world_from_cam,
//                                    intrinsic z-y-x), "camera_height_m",
//                                    "calibration_distance_m", "distances_cm",
//                                    "frames_per_sequence", "subjects": [{"id", "side",
//                                    "size", "calibration": {"keypoints", "truth"}}],
//                                    "fit": {...}, "test": {...}}
//   DIR/camera.yaml                  intrinsics (io/calibration/intrinsics_yaml.h)
//   DIR/keypoints/test.jsonl         keypoint JSON lines (io/hands/keypoints_jsonl.h)
//   DIR/keypoints/fit.jsonl          SNN fit frames
//   DIR/keypoints/calibration_sK.jsonl   Algorithm 1 sequence of subject K
//   DIR/ground_truth/<same name>.jsonl   one truth object per keypoint line, same
//                                    order: {"frame", "sequence", "subject",
//                                    "distance_cm", "environment" (indoor|outdoor),
//                                    "occluded", "pose", "complex", "distance_m",
//                                    "palm_in_cam_m": [x, y, z], "keypoints_in_cam_m":
//                                    [[x, y, z] x 21], "noise_px",
//                                    "occluded_keypoints": [i, ...],
//                                    "keypoint_noise_px": [σ x 21] (the noise each
//                                    keypoint got, image pixels, 0: a gross guess),
//                                    "world_noise_m": [σ x 21] (world landmarks, the
//                                    true hand's metres), "palm_tilt_rad"}
//                                    camera frame, metres, radians
#pragma once

#include <filesystem>

#include "hoikit/ranging/hands_mono_session.h"
#include "hoikit/ranging/session_evaluation.h"

namespace hoikit {

// Writes every file above, atomically.
void WriteHandsMonoFiles(const std::filesystem::path& dir,
                         const HandsMonoSession& session);

// Reads a session folder into a labelled data set (every file above). Errors name the
// file and line.
RangingDataset ReadHandsMonoDataset(const std::filesystem::path& dir);

}  // namespace hoikit
