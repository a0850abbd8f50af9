// The hands triangulate stage (`hoikit hands triangulate SESSION`): synchronised 2D
// hand keypoints of every camera -> 3D keypoints in the rig frame, by RANSAC over view
// pairs with a validity flag per view (seed 003 C.2, Eq. 3), refined by weighted least
// squares (multiview/batch_triangulation.h).
//
// Reads the rig (SESSION/rig.yaml), SESSION/keypoints/<camera>.jsonl (a camera the rig
// lacks is an error), and synchronises the cameras' frames from the first of:
//   1. sync/matches.csv ("matches <path>"), as `hoikit sync` writes it;
//   2. SESSION/timestamps/ ("timestamps"), synchronised here (pipeline/sync_stage.h);
//   3. the keypoints' own "t" when every line has one ("keypoint times");
//   4. equal frame numbers ("frame numbers").
// Writes hands/keypoints3d.jsonl (io/hands/hands3d_jsonl.h). With `smooth` the
// per-frame points are refined over time with constant bone lengths
// (multiview/smooth_triangulation.h) and the file holds the refined points; a keypoint
// filled from its neighbouring frames has valid_views 0. On a synthetic session
// (`hoikit simulate hands-multiview`) the result is measured against the truth: the
// true points and the labels of gross errors (multiview/evaluation.h). A run that
// triangulates no point (no synchronised row, no keypoint, no point seen by two views
// that agree) is Error(kBadInput) with the counts, and writes nothing.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/base/line_issue.h"
#include "hoikit/multiview/anipose_formulation.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/smooth_evaluation.h"
#include "hoikit/multiview/smooth_triangulation.h"
#include "hoikit/pipeline/sync_stage.h"

namespace hoikit {

struct HandsTriangulateOptions {
  std::filesystem::path rig;        // empty: SESSION/rig.yaml
  std::filesystem::path keypoints;  // folder; empty: SESSION/keypoints
  std::filesystem::path matches;    // empty: SESSION/sync/matches.csv (when it exists)
  std::filesystem::path out;        // empty: SESSION/hands/keypoints3d.jsonl
  // Method, inlier radius (pixels), noise-adaptive second pass, seed.
  BatchTriangulationOptions triangulation;
  // Scale the inlier radius by the rig's median image size / 4096: seed 003's 30 px
  // are for TACO's 4096-pixel-wide images.
  bool scale_radius = false;
  HandBatchOptions batch;  // keypoints scored below min_score are ignored
  // When synchronising here (sources 2 and 3): the tolerance, and the reference camera
  // by name (empty: the first). The tolerance is checked only then; a reference the
  // rig lacks is Error(kUsage) always.
  SyncOptions sync;
  std::string reference;
  // Refine over time (multiview/smooth_triangulation.h) with these options, or with
  // aniposelib's triangulate_optim defaults (multiview/anipose_formulation.h) for
  // comparison.
  bool smooth = false;
  SmoothTriangulationOptions smoothing;
  bool anipose_formulation = false;
  AniposeDefaults anipose;  // init_ransac: its 2D term on the valid views only

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// A malformed keypoint line that was skipped.
struct SkippedKeypointLine {
  std::filesystem::path file;
  LineIssue issue;
};

struct HandsTriangulateSummary {
  RobustMethod method = RobustMethod::kRansac;
  std::string sync_source;           // how the rows were made (see above)
  std::optional<SyncSummary> sync;   // when synchronised here (sources 2 and 3)
  std::vector<std::string> cameras;  // rig order
  std::size_t rows = 0;
  BatchTriangulationSummary triangulation;  // noise and radius per camera, rig order
  double inlier_radius_px = 0.0;            // after scaling
  std::vector<SkippedKeypointLine> skipped_lines;
  int threads = 1;
  std::optional<TriangulationEvaluation> evaluation;  // with ground truth, per frame
  // With `smooth`: the options used (aniposelib's when asked), the summary, the
  // constant edge lengths per hand side (HandLengthEdges order, metres), and with ground
  // truth the evaluation of the refined points.
  std::optional<SmoothTriangulationOptions> smoothing;
  bool anipose_formulation = false;
  std::optional<SmoothTriangulationSummary> smooth;
  std::vector<std::pair<HandSide, std::vector<double>>> edge_length_m;
  std::optional<SmoothEvaluation> smooth_evaluation;
  std::filesystem::path out;

  // Valid observations / observations (0 without observations).
  double ValidFraction() const;
  // Points per second of triangulation, over all threads.
  double KeypointsPerSecond() const;
  // One paragraph: points triangulated, method, sync source, valid views, speed and,
  // with ground truth, MPJPE against the oracle and the outlier rejection; with
  // smoothing, what it filled and its MPJPE.
  std::string BriefReport() const;
};

struct HandsTriangulateCallbacks {
  // Each malformed keypoint line, as it is skipped (also listed in the summary).
  std::function<void(const SkippedKeypointLine&)> on_skipped_line;
};

HandsTriangulateSummary TriangulateHandSession(
    const std::filesystem::path& session, const HandsTriangulateOptions& options,
    const HandsTriangulateCallbacks& callbacks = {});

// The same in memory, writing nothing (summary.out empty): what `hands fit` builds on.
struct TriangulatedHandSession {
  ViewSet views;
  SyncMatches matches;
  int reference = 0;  // the matches column whose frames name the rows
  HandBatch batch;
  BatchTriangulation result;                // per frame
  std::optional<SmoothTriangulation> smooth;  // with options.smooth
  HandsTriangulateSummary summary;
  // The result written: the smoothed one with options.smooth.
  const BatchTriangulation& written() const { return smooth ? smooth->result : result; }
};
TriangulatedHandSession TriangulateHandSessionInMemory(
    const std::filesystem::path& session, const HandsTriangulateOptions& options,
    const HandsTriangulateCallbacks& callbacks = {});

}  // namespace hoikit
