// A handover session folder (docs/handover.md "Handover session"), written by `hoikit
// simulate handover` and read by `hoikit handover`:
//
//   DIR/handover.json            what is where: {"format": "hoikit-handover",
//                                "version": 1, "seed", "fps", "camera": "camera.yaml",
//                                "objects": "objects.csv", "zone": {"min_m": [x, y, z],
//                                "max_m": [x, y, z]}, "sequences": [{"name": "seq000",
//                                "frames", "detections": "detections/seq000.jsonl",
//                                "depth": "depth/seq000", "robot": "robot/seq000.jsonl",
//                                "truth": "ground_truth/seq000.jsonl"}]}
//   DIR/camera.yaml              the colour camera's intrinsics (the depth is aligned
//                                to it), io/calibration/intrinsics_yaml.h
//   DIR/objects.csv              object classes and their box sizes (object_classes_csv.h)
//   DIR/detections/<seq>.jsonl   per-frame hand and object detections (detections_jsonl.h)
//   DIR/depth/<seq>/NNNNNN.png   aligned 16-bit depth in mm, one per frame (depth_png.h)
//   DIR/robot/<seq>.jsonl        gripper position and contact signal (robot_jsonl.h)
//   DIR/ground_truth/<seq>.jsonl the truth per frame (truth_jsonl.h)
//
// Paths are relative to DIR; "depth", "robot" and "truth" may be empty (a recording
// without a depth camera, without a robot, a real session without ground truth).
// The zone is the handover zone in the colour camera's frame, metres.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/interaction/handover_state.h"

namespace hoikit {

inline constexpr const char* kHandoverSessionFile = "handover.json";

struct HandoverSequenceFiles {
  std::string name;
  int frames = 0;
  std::string detections;
  std::string depth;  // a folder; empty: no depth
  std::string robot;  // empty: no robot stream
  std::string truth;  // empty: no ground truth
};

struct HandoverSessionFiles {
  std::uint64_t seed = 0;
  double fps = 30.0;
  std::string camera = "camera.yaml";
  std::string objects = "objects.csv";
  HandoverZone zone;
  std::vector<HandoverSequenceFiles> sequences;
};

void WriteHandoverSession(const std::filesystem::path& dir, const HandoverSessionFiles& files);
// Throws Error(kBadInput): DIR/handover.json missing (core/input_file.h), or naming the
// field for a wrong format or version, a missing key, a path that leaves the folder.
HandoverSessionFiles ReadHandoverSession(const std::filesystem::path& dir);

}  // namespace hoikit
