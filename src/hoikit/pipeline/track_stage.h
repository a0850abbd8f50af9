// The track stage (`hoikit track SESSION`; seed 004 §5.2.2-5.2.3): ArUco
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
//   track_summary.json                       (io/tracking/track_summary_json.h)
// A capture image that is missing, empty, not decodable or of another size than its
// rig camera is skipped and listed (missing_images) with its reason (warnings); a step
// where a body is seen by no camera has no pose for it (listed); never NaN. A session
// without any usable capture image is Error(kBadInput), and so are fingertips of
// session.yaml and parts of markers/fingertips.csv that differ.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/detect/aruco_detection.h"
#include "hoikit/detect/marker_region_search.h"
#include "hoikit/io/tracking/track_summary_json.h"
#include "hoikit/tracking/contacts.h"
#include "hoikit/tracking/track_sequence.h"
#include "hoikit/tracking/track_stats.h"

namespace hoikit {

struct TrackStageOptions {
  TrackOptions track;
  ArucoDetectionOptions aruco;  // `dictionary` is replaced by the session's
  // Each image searched where the markers of the object and the fingertips were at the
  // camera's previous step (detect/marker_region_search.h); `enabled = false`: every
  // image searched whole.
  MarkerRegionSearchOptions region_search;
  ContactOptions contact;
  // The rig to track with; empty: SESSION/results/rig.yaml.
  std::filesystem::path rig;
  // Write the joint rigid-grasp object_from_finger (rigid fingers only) at every step
  // where the object has a pose, instead of the per-step estimates.
  bool rigid_grasp_poses = false;

  void Check() const;
};

// What results/track_summary.json records (io/tracking/track_summary_json.h), and the
// contact points.
struct TrackStageSummary : TrackRunRecord {
  std::vector<ContactPoint> contacts;
  // For stderr: the skipped capture images with their reasons, and capture images
  // whose size differs from session.yaml's (pipeline/capture_images.h).
  std::vector<std::string> warnings;
  // Images searched whole (the others only around the previous step's markers).
  int whole_image_searches = 0;

  // Steps at which the object has no pose (the step's images are missing or show
  // too few of its markers).
  int NumStepsWithoutObjectPose() const;
  // One paragraph: steps posed per body, markers detected, what was missing, the
  // object's reprojection RMS, the wall time.
  std::string BriefReport() const;
};

// Throws Error(kBadInput) for a missing or malformed session file, a fingertip map with
// duplicate ids (from the reader, naming file and ids), an id used by both the object
// and the fingertip map, or no usable capture image.
TrackStageSummary TrackSession(const std::filesystem::path& session,
                               const TrackStageOptions& options);

}  // namespace hoikit
