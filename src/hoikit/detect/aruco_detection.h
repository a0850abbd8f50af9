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
  // kEdges and kSubpix on images wider than this (pixels; 0, the default: never): the
  // markers are searched for on a copy halved (cv::pyrDown) until it is no wider,
  // their corners refined on the full image from the coarse ones, and each marker's
  // id read again there; where that reading disagrees, and around every square the
  // coarse search found but could not read (a marker whose border touches a dark
  // neighbour merges with it at half size), the full image is searched, in a window
  // coarse_recheck_window times the square's size on each side. Measured on the
  // default box session (80 images of 1920x1080, hoikit's calibration): 1000 px cut
  // the CPU time of `hoikit track` by ~1 s (of ~6 s) but the object's largest error
  // rose from 0.035 to 0.054 deg and 0.024 to 0.032 mm (the refinement started from
  // half-size corners lands a little differently), so it is off by default.
  int max_search_width = 0;
  double coarse_recheck_window = 1.0;

  void Check() const;
};

// Detected markers (ids in the dictionary, corners in ArUco order, OpenCV pixels).
// `gray` is 8-bit, one channel. `camera`, when given, lets kEdges fit the sides as
// straight lines in undistorted coordinates (it must be the camera that took `gray`).
std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options,
                                                const Camera* camera = nullptr);

// The same, searching only `window` (pixels of `gray`, clipped to it), always at full
// resolution; corners in `gray`'s pixels. A marker whose corners lie at least ~12 px
// (ArUco's largest adaptive-threshold half-window, 11 px) inside the window is found
// with the same corners as by the whole-image search; one that the window cuts is not
// found. ArUco's size limits stay those of the whole image.
std::vector<MarkerDetection> DetectArucoMarkersInWindow(
    const cv::Mat& gray, const cv::Rect& window, const ArucoDetectionOptions& options,
    const Camera* camera = nullptr);

// Where the markers are, roughly: ArUco's search on a copy of `gray` halved
// (cv::pyrDown) until it is no wider than max_width (pixels, >= 160), the corners
// mapped back to `gray`'s pixels and not refined (about a pixel off at half size);
// for choosing where to search at full resolution. Markers whose border merges with a
// dark neighbour at the reduced size are not found.
std::vector<MarkerDetection> LocateArucoMarkersCoarsely(
    const cv::Mat& gray, int max_width, const ArucoDetectionOptions& options);

}  // namespace hoikit
