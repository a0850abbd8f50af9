// What the HTML report (html_report.h) shows of a multi-view hands session, the folder
// `hoikit simulate hands-multiview` writes and `hoikit hands triangulate` / `hands fit`
// add to (docs/formats.md "Multi-view hands"):
//
//   rig.yaml                      the cameras (frame "table")
//   hands/keypoints3d.jsonl       triangulated keypoints, validity per camera
//                                 (io/hands/hands3d_jsonl.h)
//   hands/hand_fit.jsonl          fitted hands (io/hands/hand_fit_jsonl.h)
//   hands/meshes/<side>_<frame>.ply   fitted meshes (`hands fit --meshes`)
//   ground_truth/                 true keypoints, camera offsets, gross-error labels
//                                 (io/hands/multiview_truth.h), hand_meshes.jsonl
//
// A row of keypoints3d.jsonl names the frame of the sync reference camera; its true
// frame is that frame + the reference's first_true_frame (ground_truth/cameras.csv).
// The file does not record the reference: it is taken as the rig's first camera,
// `hands triangulate`'s default. The fit is measured as `hoikit eval hand --format
// hand-fit` does (pipeline/hand_fit_truth.h, metrics/hand_eval.h), posed with hoikit's
// stand-in models (a fit made with other models is measured by `eval hand`).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/hand_fit_jsonl.h"
#include "hoikit/io/hands/hands3d_jsonl.h"
#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/metrics/hand_eval.h"
#include "hoikit/report/html_report_part.h"

namespace hoikit {

class ReportProblems;

// At most this many frames of fitted meshes go into the page (the first ones): one
// frame of two stand-in hands is ~40 kB of JSON.
inline constexpr int kReportMaxMeshFrames = 60;

struct HandMeshFrame {
  HandSide side = HandSide::kRight;
  Eigen::Matrix3Xd vertices;  // rig frame, metres
  Eigen::Matrix3Xi faces;
};

struct HandsReportData {
  ReportPart<RigFile> rig;                                    // SESSION/rig.yaml
  ReportPart<std::vector<Hands3dRow>> keypoints3d;            // hands/keypoints3d.jsonl
  ReportPart<MultiviewTruth> truth;                           // ground_truth/
  ReportPart<std::vector<FittedRow>> fit;                     // hands/hand_fit.jsonl
  ReportPart<HandEvalSummary> fit_evaluation;                 // fit against truth
  std::map<std::int64_t, std::vector<HandMeshFrame>> meshes;  // by frame
  std::string meshes_absent;                                  // why there are none
};

// Reads the parts above (every failure an absent part, a malformed file a problem).
HandsReportData LoadHandsReportData(const std::filesystem::path& session,
                                    ReportProblems& problems);

// The true keypoints of a row's frame (0 left, 1 right), or nullopt outside the truth.
std::optional<std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2>> TrueHandsAt(
    const MultiviewTruth& truth, std::int64_t reference_frame);

// MPJPE per keypoint of the triangulated points against the truth: every non-null
// point of a row inside the truth's frames. Means from metrics/point_errors.h.
struct HandKeypointErrors {
  std::array<int, kNumHandKeypoints> points{};       // points with truth
  std::array<double, kNumHandKeypoints> mpjpe_mm{};  // 0 where points is 0
  int total_points = 0;
  double mpjpe_mm_all = 0.0;  // mean over every point with truth
};
HandKeypointErrors ComputeHandKeypointErrors(const std::vector<Hands3dRow>& rows,
                                             const MultiviewTruth& truth);

// Per camera: how often RANSAC kept its detections (keypoints3d.jsonl's "valid").
struct HandCameraValidity {
  std::string camera;
  long hand_views = 0;      // (row, hand) pairs the camera saw
  long kept_views = 0;      // of which at least one keypoint was kept
  long kept_keypoints = 0;  // keypoints kept, of 21 per hand view
  // From the truth's labels, over every captured frame: keypoints seen, gross errors.
  long true_seen = 0, true_gross = 0;

  double KeptViewFraction() const;      // kept_views / hand_views (0 without views)
  double KeptKeypointFraction() const;  // kept_keypoints / (21 hand_views)
  double GrossFraction() const;         // true_gross / true_seen
};
// In `cameras` order; a camera of the rows not in `cameras` is appended.
std::vector<HandCameraValidity> ComputeHandCameraValidity(
    const std::vector<Hands3dRow>& rows, const std::vector<std::string>& cameras,
    const MultiviewTruth* truth);

}  // namespace hoikit
