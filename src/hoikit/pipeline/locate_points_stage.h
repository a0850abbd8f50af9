// The locate-points stage (`hoikit locate-points`): camera poses from surveyed points
// (seed 003 B.1) written as a rig YAML in the points' frame ("world").
//
// Reads the surveyed points (io/calibration/surveyed_points_csv.h), every camera's
// intrinsics <intrinsics>/<camera>.yaml (as `hoikit calibrate` writes them) and its
// annotated pixels <pixels>/<camera>.csv. The cameras are those with intrinsics, in
// name order. A camera without a pixels file, with too few usable points or without a
// consistent pose fails alone; the others are written. A pixels file of a camera
// without intrinsics is reported as a warning. No camera located is Error(kBadInput).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/calib/surveyed_pnp.h"

namespace hoikit {

struct LocatePointsOptions {
  std::filesystem::path points;      // world.csv
  std::filesystem::path pixels;      // folder of <camera>.csv
  std::filesystem::path intrinsics;  // folder of <camera>.yaml
  std::filesystem::path out;         // the rig YAML written
  SurveyedPnpOptions pnp;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct LocatedCamera {
  std::string name;
  SurveyedPose pose;  // pose.ok false: pose.failure says why
};

struct LocatePointsSummary {
  int points = 0;                      // surveyed points read
  std::vector<LocatedCamera> cameras;  // name order
  std::vector<std::string> warnings;
  std::filesystem::path output;
  double seconds = 0.0;
  int NumFailed() const;
};

LocatePointsSummary LocateFromPoints(const LocatePointsOptions& options);

}  // namespace hoikit
