// What the tracking section shows of results/track_summary.json
// (io/tracking/track_summary_json.h): the reprojection tables with their error
// directions (seed 004 Tables 6.3-6.5, Figs. 6.5/6.7) and each fingertip's rigid-grasp
// check, read back with io/base/json_value's typed getters.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/tracking/track_stats.h"

namespace hoikit {

// One fingertip's "rigid_grasp" figures (degrees, millimetres, pixels).
struct RigidGraspFigures {
  std::string finger;
  bool rigid = false, ok = false;
  int steps_used = 0, steps_compared = 0;
  double reproj_rms_px = 0.0;
  double rot_dev_deg_max = 0.0, rot_dev_deg_rms = 0.0;
  double trans_dev_mm_max = 0.0, trans_dev_mm_rms = 0.0;
};

struct TrackSummaryFigures {
  std::vector<BodyErrorTable> tables;  // object first, then each finger
  std::vector<RigidGraspFigures> rigid_grasp;  // fingers that have the check
  int steps_total = 0;
};

// Throws Error(kBadInput) naming the file and key when the file is not such a
// document (a key missing or of the wrong type).
TrackSummaryFigures ReadTrackSummaryFigures(const std::filesystem::path& path);

}  // namespace hoikit
