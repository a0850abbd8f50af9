// Reprojection-error tables in the layout of seed 004 Tables 6.3-6.5: per body
// (object, each fingertip) and camera the mean, std and median corner error and the
// number of markers, an overall row, and the body's error-direction figures
// (error_direction.h). Only the inlier markers of each pose enter, at the final pose.
#pragma once

#include <string>
#include <vector>

#include "hoikit/core/error_stats.h"
#include "hoikit/tracking/body_pose.h"
#include "hoikit/tracking/error_direction.h"
#include "hoikit/tracking/track_sequence.h"

namespace hoikit {

struct ErrorTableRow {
  std::string camera;  // "overall" for the last row
  ErrorStats stats;    // over corners, pixels
  int num_markers = 0;
};

struct BodyErrorTable {
  std::string body;                 // "object" or a finger name
  std::vector<ErrorTableRow> rows;  // one per camera (rig order), then overall
  ErrorDirection direction;         // over every camera

  const ErrorTableRow& overall() const { return rows.back(); }
};

// One body's solves: its views and result at each step.
struct SolvedBody {
  const std::vector<BodyView>* views = nullptr;
  const BodyPoseResult* result = nullptr;
};

BodyErrorTable MakeBodyErrorTable(const std::string& body,
                                  const std::vector<std::string>& cameras,
                                  const std::vector<SolvedBody>& solves);

// The object's table (Table 6.3), then one per finger (Table 6.4; their overall rows
// are Table 6.5).
std::vector<BodyErrorTable> MakeTrackTables(const TrackResult& result,
                                            const std::vector<std::string>& cameras,
                                            const std::vector<std::string>& fingers);

}  // namespace hoikit
