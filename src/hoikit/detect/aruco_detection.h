// ArUco markers in an image (OpenCV 4.6 cv::aruco), corners refined to subpixel.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hoikit/markers/marker_detection.h"
#include "hoikit/camera/camera.h"
#include "hoikit/markers/aruco_dictionary.h"
#include "hoikit/detect/marker_edge_refinement.h"

namespace hoikit {

enum class CornerRefinement {
  // Lines fitted to the four sides' subpixel edge points, intersected
  // (marker_edge_refinement.h); a marker where that fails keeps OpenCV's
  // cornerSubPix corners.
  kEdges,
  kSubpix,  // OpenCV's cornerSubPix around each corner (cv::aruco CORNER_REFINE_SUBPIX)
  kNone,    // the corners of the polygon ArUco fitted to the thresholded contour
};

struct ArucoDetectionOptions {
  std::string dictionary = "DICT_4X4_250";  // an OpenCV predefined dictionary name
  CornerRefinement refinement = CornerRefinement::kEdges;
  MarkerEdgeRefinementOptions edges;  // kEdges; `cells` is set from the dictionary
  // kSubpix (and kEdges' fallback): subpixel search half-window (pixels) and stop
  // criteria.
  int refine_half_window = 5;
  int refine_max_iterations = 50;
  double refine_min_accuracy_px = 0.01;

  void Check() const;
};

// Detected markers (ids in the dictionary, corners in ArUco order, OpenCV pixels).
// `gray` is 8-bit, one channel. `camera`, when given, lets kEdges fit the sides as
// straight lines in undistorted coordinates (it must be the camera that took `gray`).
std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options,
                                                const Camera* camera = nullptr);

}  // namespace hoikit
