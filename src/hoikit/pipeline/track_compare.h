// `hoikit compare` for the track stage: results/object_poses.yaml and
// results/fingertip_poses.yaml against ground_truth/, the reprojection figures of
// results/track_summary.json, and results/contacts.csv against the simulator's
// ground_truth/contact_forces.csv.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hoikit {

struct BodyTrackComparison {
  int steps_tracked = 0;    // steps with a pose in results/
  int steps_total = 0;      // steps with a true pose
  int steps_multiview = 0;  // tracked with >= 2 cameras (from the pose quality)
  double rot_err_deg_max = 0.0, trans_err_mm_max = 0.0;  // over every tracked step
  double rot_err_deg_rms = 0.0, trans_err_mm_rms = 0.0;
  // Over the steps seen by at least two cameras (the fingertips' accuracy criterion).
  double rot_err_deg_max_multiview = 0.0, trans_err_mm_max_multiview = 0.0;
  // Per tracked step: the error and the pose's own 1-sigma figures (pose quality;
  // negative when the file has none), to tell a bias (error of many sigmas) from a
  // lack of information (sigma above the target).
  struct Step {
    int step = 0;
    int num_cameras = 0;  // 0 when the file has no quality
    double rot_err_deg = 0.0, trans_err_mm = 0.0;
    double rot_sigma_deg = -1.0, trans_sigma_mm = -1.0;
  };
  std::vector<Step> steps;
  std::optional<double> reproj_mean_px;      // from results/track_summary.json
  std::optional<double> contact_err_mm_max;  // fingertips: against the true contacts
};

struct TrackComparison {
  bool has_results = false;  // results/object_poses.yaml present
  BodyTrackComparison object;
  std::map<std::string, BodyTrackComparison> fingertips;

  // One paragraph: the object's steps and largest errors, the fingertips' largest.
  std::string BriefReport() const;
};

// Empty (has_results = false) when the session has not been tracked. Throws
// Error(kBadInput) when the session has no ground-truth poses.
TrackComparison CompareTracking(const std::filesystem::path& session);

}  // namespace hoikit
