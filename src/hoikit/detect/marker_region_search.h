// ArUco markers of a camera's image sequence, searched for only where the bodies of
// interest were in the camera's previous image, with the whole image searched
// whenever that may miss one.
//
// The region: the bounding box of the previous image's markers of interest (the
// object's and the fingertips'; the box's markers elsewhere are never used for
// tracking), grown on each side by margin_fraction of its larger side and at least
// margin_px. Inside it the markers are found with the corners of the whole-image
// search (aruco_detection.h, DetectArucoMarkersInWindow); markers of other ids are
// found only where they fall into it.
//
// The whole image is searched instead (automatically, in the same call) when
//  - the previous image has no marker of interest (the first image, a body out of view
//    or missing images before), or
//  - a marker of interest found in the region, or one seen in the previous image and
//    missing now moved by its body's mean shift, comes within guard_px of a side of
//    the region that is not the image's border (the body is leaving the region; a
//    marker the region cuts is not found there).
// When a body of interest has no marker in the region (it may have jumped out of it,
// turned away or come back into view elsewhere: the cases cannot be told apart here),
// the whole image is searched at reduced size for its markers (the lookout), and at
// full resolution around each one found there; with lookout_width = 0, the whole image
// is searched instead when a body seen in the previous image is missing.
// Measured on the default box session (hoikit simulate box --seed 1, 4 cameras of
// 1920x1080, 20 steps, 18 deg per step): docs/tracking.md, "Speed".
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/detect/aruco_detection.h"
#include "hoikit/markers/marker_detection.h"

namespace hoikit {

struct MarkerRegionSearchOptions {
  // false: every image is searched whole (DetectArucoMarkers).
  bool enabled = true;
  // The region's growth on each side: this fraction of the previous markers' bounding
  // box's larger side (a body's motion between images scales with its image size),
  // and at least margin_px pixels.
  double margin_fraction = 0.5;
  int margin_px = 64;
  // Markers within this many pixels of a region side inside the image send the search
  // to the whole image (at least ArUco's largest adaptive-threshold half-window, 11 px,
  // so that the markers kept were found as the whole-image search finds them).
  int guard_px = 16;
  // When a body of interest has no marker in the region (lost since the previous image,
  // turned away, or not seen for a while), the whole image is searched on a copy halved
  // until no wider than this (pixels, LocateArucoMarkersCoarsely), and at full
  // resolution around each of its markers found there. 0: the whole image is searched
  // at full resolution instead, when a body of the previous image is not in the region.
  int lookout_width = 960;

  void Check() const;
};

struct MarkerRegionSearch {
  std::vector<MarkerDetection> markers;  // as DetectArucoMarkers' (ids, ArUco order)
  bool whole_image = true;               // the whole image was searched (in the end)
  // The region searched first (image pixels); empty when the whole image was searched
  // straight away.
  cv::Rect region;
  // Why the whole image was searched; empty when the region sufficed.
  std::string reason;
  // Whether the lookout ran (a body missing from the region), and the markers of
  // interest it found outside the region.
  bool looked_out = false;
  int found_outside = 0;
};

// `previous`: the markers found in this camera's previous image (empty: none). `bodies`:
// the ids of each body of interest (an id in none is not of interest). `gray` and
// `camera` as for DetectArucoMarkers.
MarkerRegionSearch DetectArucoMarkersNear(const cv::Mat& gray,
                                          const std::vector<MarkerDetection>& previous,
                                          const std::vector<std::vector<int>>& bodies,
                                          const MarkerRegionSearchOptions& region_options,
                                          const ArucoDetectionOptions& options,
                                          const Camera* camera = nullptr);

}  // namespace hoikit
