// Hand-object motion sequences for the motion-forecasting errors of seed 003 §F
// (Eq. 12), as CSV (io/base/csv.h), one row per predicted (or true) frame:
//
//   horizon,frame,j0_x,j0_y,j0_z,...,j20_x,j20_y,j20_z,tx,ty,tz,r00,r01,...,r22
//   seq01_t120,0,0.012,-0.034,0.51,...
//
// `horizon` names one predicted horizon (any text), `frame` the frame within it (an
// integer); j<i>_x/y/z the hand joints in metres (any joint count: the j<i>_x columns
// present, numbered from 0 without gaps), tx/ty/tz the object translation in metres and
// r00..r22 its rotation matrix row-major. Predictions and truth are matched by
// (horizon, frame); each pair appears once per file. See docs/formats.md.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

namespace hoikit {

struct MotionFrame {
  Eigen::Matrix3Xd joints;                                  // metres
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();    // metres
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // as in the file
  int line = 0;                                             // in the file
};

struct MotionFile {
  std::string source;
  int joints = 0;
  std::map<std::pair<std::string, int>, MotionFrame> frames;  // (horizon, frame)
};

// Errors (bad input) name the file, line and column: a missing column, a joint column
// out of sequence, a value that is not a finite number, a repeated (horizon, frame).
MotionFile ReadMotionCsv(const std::filesystem::path& path);

}  // namespace hoikit
