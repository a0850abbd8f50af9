// The robot's side of a handover, JSON lines, one object per colour frame (or fewer:
// frames without a line have no robot data), docs/handover.md "Handover session":
//
//   {"frame": 12, "t": 0.400, "gripper_in_cam_m": [x, y, z], "contact": false}
//
// the gripper's tool centre point in the colour camera's frame (metres; the robot's
// pose chained with its hand–eye calibration) and the gripper's contact signal (a
// force threshold or a closed-gripper switch); either may be null or absent.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/base/line_issue.h"

namespace hoikit {

struct RobotSample {
  std::int64_t frame = 0;
  double t = 0.0;  // seconds
  std::optional<Eigen::Vector3d> gripper_in_cam;  // metres
  std::optional<bool> contact;
};

struct RobotStream {
  std::map<std::int64_t, RobotSample> by_frame;
  std::vector<LineIssue> skipped;  // malformed lines, reported and skipped
};

std::string RobotSampleToJson(const RobotSample& sample);
// Throws Error(kBadInput) naming source, line and field.
RobotSample ParseRobotLine(std::string_view line, const std::string& source, int line_number);
// A missing file is Error(kIo); malformed lines are skipped and listed.
RobotStream ReadRobotJsonl(const std::filesystem::path& path);
void WriteRobotJsonl(const std::filesystem::path& path, const std::vector<RobotSample>& samples);

}  // namespace hoikit
