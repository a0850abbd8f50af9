// ArUco markers in an image (OpenCV 4.6 cv::aruco), corners refined to subpixel.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hoikit/calib/marker_detection.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {

struct ArucoDetectionOptions {
  std::string dictionary = "DICT_4X4_250";  // an OpenCV predefined dictionary name
  // Corner refinement: subpixel search half-window (pixels) and stop criteria.
  int refine_half_window = 5;
  int refine_max_iterations = 50;
  double refine_min_accuracy_px = 0.01;

  void Check() const;
};

// Detected markers (ids in the dictionary, corners in ArUco order, OpenCV pixels).
// `gray` is 8-bit, one channel.
std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options);

}  // namespace hoikit
