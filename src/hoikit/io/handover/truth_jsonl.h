// The ground truth of a simulated handover sequence, JSON lines, one object per frame
// in the order of the detections (docs/handover.md "Handover session"):
//
//   {"frame": 12, "t": 0.400, "state": "grasp", "gate": "hand_object", "target": 0,
//    "hand_visible": true, "palm_in_cam_m": [x, y, z], "hand_object_distance_m": 0.08,
//    "hand_object_gap_m": 0.004,
//    "objects": [{"id": 0, "class": "cup", "box": [x0, y0, x1, y1], "visible": true,
//                 "cam_from_object": [[...], [...], [...], [0, 0, 0, 1]]}, ...]}
//
// "state" the true handover state (interaction/handover_state.h's rules on the true
// motion), "gate" the true decision (hand_object while some hand keypoint is within
// the contact margin of the target object's surface), "target" the id of the object
// the hand reaches for and carries (-1 when the gate is not hand_object), "box" the
// object's true image box, "cam_from_object" its true pose (metres), the
// hand–object distance palm centre to target centre, the gap the closest keypoint's
// distance to the target's surface.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/interaction/handover_state.h"
#include "hoikit/interaction/pixel_box.h"
#include "hoikit/interaction/proximity_gate.h"

namespace hoikit {

struct TruthObject {
  int id = 0;
  std::string class_name;
  PixelBox box;
  bool visible = true;
  Rigid3d cam_from_object;
};

struct HandoverTruth {
  std::int64_t frame = 0;
  double t = 0.0;
  HandoverState state = HandoverState::kIdle;
  GateDecision gate = GateDecision::kNoHand;
  int target = -1;
  bool hand_visible = false;
  std::optional<Eigen::Vector3d> palm_in_cam;
  double hand_object_distance_m = 0.0;
  double hand_object_gap_m = 0.0;
  std::vector<TruthObject> objects;
};

std::string TruthToJson(const HandoverTruth& truth);
// Throws Error(kBadInput) naming the line and field; kIo for a missing file.
std::vector<HandoverTruth> ReadTruthJsonl(const std::filesystem::path& path);
void WriteTruthJsonl(const std::filesystem::path& path, const std::vector<HandoverTruth>& truth);

}  // namespace hoikit
