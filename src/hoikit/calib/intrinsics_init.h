// Initial intrinsics from OpenCV (internal to calib/): calibrateCamera for the
// radial-tangential models (on at most 12 views spread over the sequence, the other
// views' poses by solvePnP with that camera; intrinsics_init.cc says why), cv::fisheye::calibrate for the fisheye model (falling back
// to a pinhole initialisation when it fails, as it does on some view sets).
#pragma once

#include <string>
#include <vector>

#include "hoikit/calib/intrinsics.h"

namespace hoikit {

struct IntrinsicsInit {
  Camera camera;
  std::vector<Rigid3d> cam_from_board;  // per view, in input order
  double rms_px = 0.0;                  // OpenCV's RMS (of the views it calibrated on)
  std::string method;                   // "cv::calibrateCamera", ...
};

// Throws Error(kBadInput) when OpenCV cannot calibrate at all.
IntrinsicsInit InitializeIntrinsics(const std::vector<BoardView>& views, int width,
                                    int height, CameraModel model);

}  // namespace hoikit
