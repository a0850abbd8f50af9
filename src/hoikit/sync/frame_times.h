// One camera's frame timestamps: frame numbers and capture times in that camera's own
// clock (seconds), as read from a timestamps CSV (frame, timestamp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hoikit {

struct FrameTimes {
  std::string camera;
  std::vector<std::int64_t> frames;
  std::vector<double> t;  // seconds, the camera's clock; same length as frames
};

// Sorts the frames by time (stable, so equal times keep their order) and returns how
// many were out of order: frames whose time is earlier than a frame listed before them.
int SortByTime(FrameTimes* times);

// Median interval between consecutive frames (seconds) of a sorted stream; 0 with
// fewer than two frames.
double MedianFramePeriod(const FrameTimes& times);

// Index of the frame whose time is nearest `t` in a sorted stream; -1 when empty.
int NearestFrame(const FrameTimes& times, double t);

}  // namespace hoikit
