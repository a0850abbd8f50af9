// hoikit simulate hands-multiview as a stage: builds the multi-view hand world
// (sim/hands_multiview_world.h) and writes it as a session folder (docs/formats.md
// "Multi-view hands"), every file through io/:
//
//   rig.yaml                       the cameras (io/calibration/rig_yaml.h), frame "table"
//   timestamps/<camera>.csv        frame,timestamp (the camera's clock;
//   io/hands/sync_files.h) sync/events.csv                camera,t: a flash seen by every
//   camera keypoints/<camera>.jsonl       2D keypoints (io/hands/keypoints_jsonl.h)
//   ground_truth/                  keypoints3d.jsonl, cameras.csv, labels/<camera>.csv
//                                  (io/hands/multiview_truth.h, which reads them back)
//                                  and, with mesh hands, hand_meshes.jsonl: each hand's
//                                  true shape, pose and vertices
//                                  (io/hands/mesh_truth_jsonl.h)
//   object/object.ply, poses.csv   with a held object (world.held_object_radius): its
//                                  closed mesh (object frame, metres) and rig_from_object
//                                  per frame of the FIRST camera (the sync reference by
//                                  default), mesh "o" (io/benchmarks/mesh_poses_csv.h):
//                                  what `hoikit hands fit --object --object-poses` reads
#pragma once

#include <filesystem>

#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/sim/hands_multiview_world.h"

namespace hoikit {

struct HandsMultiviewSessionOptions {
  HandsMultiviewOptions world;
  // Mesh hands: .hkm model files for the left and right hands (hoikit hand-model
  // import); empty: hoikit's stand-in (world.hand_models, when set, win).
  std::filesystem::path left_model, right_model;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandsMultiviewSessionSummary {
  int cameras = 0;
  int frames = 0;              // true capture instants
  long hand_views = 0;         // hands reported over all cameras and frames
  long gross_error_views = 0;  // of which at least one keypoint is a gross error
  bool mesh_hands = false;       // hands driven by a mesh model (truth has meshes)
  std::array<std::string, 2> hand_models;  // left, right: the models' descriptions
};

// Builds the world and writes it under `dir` (created if missing; files with the same
// names are replaced). Throws Error(kIo) naming the path when it cannot be written.
HandsMultiviewSessionSummary WriteHandsMultiviewSession(
    const std::filesystem::path& dir, const HandsMultiviewSessionOptions& options);

// Writes an in-memory world (the files above).
void WriteHandsMultiviewWorld(const std::filesystem::path& dir,
                              const HandsMultiviewWorld& world);

// The world's ground truth as io/hands/multiview_truth.h stores it.
MultiviewTruth ToMultiviewTruth(const HandsMultiviewWorld& world);

}  // namespace hoikit
