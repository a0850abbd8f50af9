// The hands fit stage (`hoikit hands fit SESSION`): a hand mesh model fitted to each
// hand of a multi-view session with seed 003's losses (C.3, Eq. 4-9; handfit/hand_fit.h).
// It triangulates the session in memory first, as `hands triangulate` does
// (pipeline/hands_triangulate_stage.h: RANSAC per frame, optionally --smooth), and fits
// to what that kept: the 2D keypoints of the valid views (Eq. 6's valid_c[i]) and the
// triangulated keypoints (Eq. 7).
//
// Reads: SESSION/rig.yaml, keypoints/, timestamps/ (or sync/matches.csv), and the
// models (.hkm files, io/hands/hand_mesh_file.h; default hoikit's stand-in, which a
// synthetic session's hands are made of). Writes hands/hand_fit.jsonl
// (io/hands/hand_fit_jsonl.h) and with `meshes` one PLY per frame and hand,
// hands/meshes/<side>_<frame>.ply (a sequence a viewer loads). On a synthetic session
// the fit is measured against ground_truth/: MPJPE of the fitted keypoints, and with
// mesh truth (io/hands/mesh_truth_jsonl.h) MPVPE and PA-MPVPE, next to the MPJPE of
// the triangulated keypoints on the same frames and of the per-frame oracle.
//
// With an object (object_mesh, a closed PLY mesh in its own frame, and object_poses,
// rig_from_object per frame of the sync reference camera, io/benchmarks/mesh_poses_csv.h
// mesh "o"; a simulated session's object/), every hand is fitted with penetration and
// attraction (Eq. 10, 11) in the frames that have a pose, and the summary has the
// penetration volume (handfit/contact.h PenetrationVolume) and, against mesh truth,
// the fraction of the hand vertices in contact in the truth (within 2 mm of the
// object's surface) that stay within 2 mm of it.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/handfit/hand_fit.h"
#include "hoikit/pipeline/hands_triangulate_stage.h"

namespace hoikit {

struct HandsFitOptions {
  HandsTriangulateOptions triangulate;  // its `out` is not used
  HandFitOptions fit;
  // .hkm model files (left, right); empty: hoikit's stand-in.
  std::array<std::filesystem::path, 2> models;
  std::filesystem::path out;  // empty: SESSION/hands/hand_fit.jsonl
  bool meshes = false;        // also write hands/meshes/<side>_<frame>.ply
  std::filesystem::path object_mesh;   // closed PLY mesh (object frame, metres)
  std::filesystem::path object_poses;  // with object_mesh: mesh poses CSV, mesh "o"

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandFitEvaluation {
  int frames = 0;                  // fitted hand-frames with truth
  double mpjpe_mm = 0.0;           // fitted keypoints vs truth
  double pa_mpjpe_mm = 0.0;        // after Procrustes alignment (with scale)
  double triangulated_mpjpe_mm = 0.0;  // the triangulated keypoints used, same frames
  int triangulated_points = 0;
  double oracle_mpjpe_mm = 0.0;    // per-frame triangulation on the true inliers
  bool has_mesh = false;           // mesh truth with the model's vertex count
  double mpvpe_mm = 0.0;
  double pa_mpvpe_mm = 0.0;
  // With an object and mesh truth: hand vertices within 2 mm of the object's surface
  // in the truth, and the fraction of them the fit keeps within 2 mm.
  int contact_vertices = 0;
  double contact_fraction = 0.0;
  // The fingertips among them (the model's 5 tip_vertices within 2 mm of the surface in
  // the truth): how many (over all hand-frames), the fitted tips' distances to the
  // surface (max and median, mm), the fraction within 2 mm, and the largest excess of
  // a fitted tip's distance over its true tip's (mm; what the fit adds: a true tip up
  // to 2 mm away counts as in contact).
  int contact_fingertips = 0;
  double contact_fingertip_excess_max_mm = 0.0;
  double contact_fingertip_max_mm = 0.0;
  double contact_fingertip_median_mm = 0.0;
  double contact_fingertip_fraction = 0.0;
};

struct HandObjectSummary {
  int hand_frames = 0;           // fitted hand-frames with an object pose
  double penetration_mm3 = 0.0;  // mean penetration volume over them, mm^3
  double max_penetration_mm3 = 0.0;
};

struct HandsFitSideSummary {
  HandSide side = HandSide::kRight;
  std::string model;  // the model's description
  HandFitSummary fit;
  Eigen::VectorXd shape;
  double mean_reprojection_px = 0.0;  // over fitted frames
  double mean_keypoint3d_mm = 0.0;
};

struct HandsFitSummary {
  HandsTriangulateSummary triangulate;
  std::vector<HandsFitSideSummary> sides;  // left, right (sides with frames)
  int hand_frames = 0;     // fitted, both hands
  int skipped_frames = 0;  // too few triangulated keypoints, both hands
  double fit_seconds = 0.0;
  std::optional<HandFitEvaluation> evaluation;
  std::optional<HandObjectSummary> object;  // with an object
  std::filesystem::path out;
  int meshes_written = 0;

  // Fitted hand-frames per second of fitting (all steps, all threads).
  double FramesPerSecond() const;
  // One paragraph: what was fitted, at what speed, and the errors against the truth.
  std::string BriefReport() const;
};

HandsFitSummary FitHandSession(const std::filesystem::path& session,
                               const HandsFitOptions& options,
                               const HandsTriangulateCallbacks& callbacks = {});

}  // namespace hoikit
