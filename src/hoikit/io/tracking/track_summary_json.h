// results/track_summary.json: what one run of the track stage did (written by `hoikit
// track`, printed by `hoikit track --json`, read back by `hoikit compare`). One JSON
// object, keys sorted, pretty-printed with two spaces and a final newline; lengths in
// mm and angles in degrees where the key says so, pixels elsewhere, seconds in
// "timing_s". Never NaN: an absent value is an absent key.
//
//   {"cameras": ["front", "left", ...], "fingers": ["thumb", ...], "steps_total": 20,
//    "rig": "SESSION/results/rig.yaml", "cameras_not_in_rig": [],
//    "missing_images": [], "detections": 1234,
//    "object": {"steps_tracked": 20, "single_view_steps": [], "steps_without_pose": [],
//               "reproj_mean_px": 0.09, "reproj_rms_px": 0.11},
//    "fingertips": {"thumb": {...the object's keys..., "rigid_grasp": {"rigid": false,
//                   "ok": true, "steps_used": 20, "steps_compared": 20,
//                   "reproj_rms_px": 0.1, "rot_dev_deg_max": 0.2, ...,
//                   "object_from_finger": [16 numbers, row-major]}}},
//    "tables": [{"body": "object", "rows": [{"camera": "left", "mean_px": ...,
//                "std_px", "median_px", "rms_px", "max_px", "num_markers",
//                "num_corners"}, ..., {"camera": "overall", ...}],
//                "error_direction": {"count", "bias_px": [x, y],
//                "covariance_px2": [[xx, xy], [yx, yy]], "ellipse_1sigma":
//                {"major_px", "minor_px", "major_angle_deg"}}}, ...],
//    "steps": [{"step": 0, "missing_cameras": [], "unmatched_detections": 0,
//               "reidentified_detections": 0, "object": {"ok": true,
//               "num_cameras": 4, "single_view": false, "num_markers": 30,
//               "num_outliers": 0, "num_corner_outliers": 0,
//               "num_oblique_markers": 2, "reproj_rms_px": 0.1,
//               "reproj_mean_px": 0.09, "rot_sigma_deg": 0.01,
//               "trans_sigma_mm": 0.02}, "fingers": {"thumb": {...}}}, ...],
//    "outputs": ["SESSION/results/object_poses.yaml", ...],
//    "timing_s": {"detect": 1.2, "solve": 0.4, "write": 0.1, "total": 1.8}}
//
// A body without a pose at a step has {"ok": false, "failure": "..."} there.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/tracking/track_sequence.h"
#include "hoikit/tracking/track_stats.h"

namespace hoikit {

// What the file records of a track run. The track stage's summary extends it.
struct TrackRunRecord {
  std::filesystem::path rig;         // the rig file used
  std::vector<std::string> cameras;  // rig cameras, rig order
  std::vector<std::string> fingers;
  int steps_total = 0;
  std::vector<std::string> not_in_rig;      // session cameras the rig lacks
  std::vector<std::string> missing_images;  // paths of missing / unreadable images
  int detections = 0;                       // markers detected, all images
  TrackResult result;
  std::vector<BodyErrorTable> tables;  // object, then each finger
  std::vector<std::filesystem::path> outputs;
  double detect_s = 0.0;  // image decoding + marker detection (wall)
  double solve_s = 0.0;   // all pose solves (wall)
  double write_s = 0.0;
  double seconds = 0.0;
};

// The document above.
nlohmann::json TrackSummaryJson(const TrackRunRecord& record);

// Writes TrackSummaryJson(record) to `path` atomically.
void WriteTrackSummaryJson(const std::filesystem::path& path,
                           const TrackRunRecord& record);

// The mean reprojection errors (pixels) of the bodies' final poses, as the file
// records them under "object" and "fingertips".
struct TrackSummaryReprojection {
  std::optional<double> object_mean_px;
  std::map<std::string, double> fingertip_mean_px;  // by finger
};

// Nothing when the file does not exist. Throws Error(kBadInput) naming the file when
// it is not JSON.
TrackSummaryReprojection ReadTrackSummaryReprojection(const std::filesystem::path& path);

}  // namespace hoikit
