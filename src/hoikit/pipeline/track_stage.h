// The track stage (`hoikit track SESSION`, issue 4; seed 004 §5.2.2-5.2.3): ArUco
// markers in every capture image -> the object's pose box_from_object per step and
// each fingertip's object_from_finger per step (tracking/track_sequence.h), the
// rigid-grasp solve, contact points, and the reprojection tables of Tables 6.3-6.5.
//
// Reads session.yaml, markers/object.csv and markers/fingertips.csv, the rig
// (results/rig.yaml from `hoikit locate`, or another rig file such as
// ground_truth/rig.yaml) and capture/step_NNN/<camera>.png. Writes under results/:
//   object_poses.yaml  fingertip_poses.yaml   (pose YAML with per-pose quality)
//   contacts.csv                             (io/contacts_csv.h)
//   meshes/object.ply  meshes/<finger>.ply   (body-frame boxes bounding the markers)
//   scene.mlp                                (MeshLab project, one layer per body and
//                                             step; step 0 visible)
//   track_summary.json                       (the summary below, track_report.h)
// A missing or unreadable image is skipped and listed; a step where a body is seen
// by no camera has no pose for it (listed); never NaN.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/detect/aruco_detection.h"
#include "hoikit/tracking/contacts.h"
#include "hoikit/tracking/track_sequence.h"
#include "hoikit/tracking/track_stats.h"

namespace hoikit {

struct TrackStageOptions {
  TrackOptions track;
  ArucoDetectionOptions aruco;  // `dictionary` is replaced by the session's
  ContactOptions contact;
  // The rig to track with; empty: SESSION/results/rig.yaml.
  std::filesystem::path rig;
  // Write the joint rigid-grasp object_from_finger (rigid fingers only) at every step
  // where the object has a pose, instead of the per-step estimates.
  bool rigid_grasp_poses = false;

  void Check() const;
};

struct TrackStageSummary {
  std::filesystem::path rig;         // the rig file used
  std::vector<std::string> cameras;  // rig cameras, rig order
  std::vector<std::string> fingers;
  int steps_total = 0;
  std::vector<std::string> not_in_rig;      // session cameras the rig lacks
  std::vector<std::string> missing_images;  // paths of missing / unreadable images
  int detections = 0;                       // markers detected, all images
  TrackResult result;
  std::vector<BodyErrorTable> tables;  // object, then each finger
  std::vector<ContactPoint> contacts;
  std::vector<std::filesystem::path> outputs;
  double detect_s = 0.0;  // image decoding + marker detection (wall)
  double solve_s = 0.0;   // all pose solves (wall)
  double write_s = 0.0;
  double seconds = 0.0;
};

// Throws Error(kBadInput) for a missing or malformed session file, a fingertip map with
// duplicate ids (from the reader, naming file and ids) or an id used by both the object
// and the fingertip map.
TrackStageSummary TrackSession(const std::filesystem::path& session,
                               const TrackStageOptions& options);

}  // namespace hoikit
