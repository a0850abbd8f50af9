// Camera poses in the box frame from the box's markers (seed 004 §5.2.1): per camera a
// robust marker PnP (marker_pnp.h) over every capture image, then one joint Ceres
// refinement (Huber loss) over every corner of every image of every camera, with the
// intrinsics held fixed. The box and the cameras are static during a capture, so
// every step adds observations of the same cam_from_box.
//
// A detection whose id the box map lacks is ignored and counted. A detection with a
// known id whose corners disagree with the camera's pose (misdetection, a marker on a
// moving body sharing an id) is an outlier: after the robust PnP, and again after the
// joint refinement when its RMS exceeds outlier_px, and is counted too.
#pragma once

#include <string>
#include <vector>

#include "hoikit/core/error_stats.h"
#include "hoikit/markers/marker_detection.h"
#include "hoikit/markers/marker_pnp.h"
#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/marker_map.h"

namespace hoikit {

// What one camera saw: its (calibrated) intrinsics and the detections of each image.
struct CameraMarkerViews {
  std::string name;
  Camera camera;
  std::vector<std::vector<MarkerDetection>> images;  // per capture image (step)
};

struct ExtrinsicsOptions {
  MarkerPnpOptions pnp;  // the robust initialisation
  // Huber loss scale of the joint refinement, pixels (above ArUco corner noise).
  double huber_px = 1.0;
  // After the joint refinement, an observation whose corner RMS exceeds this (pixels)
  // is dropped and the refinement repeated once.
  double outlier_px = 2.0;
  // A camera with fewer inlier marker observations than this is not located.
  int min_markers = 2;
  int max_iterations = 100;
  int num_threads = 1;  // Ceres threads

  void Check() const;
};

// One marker id's reprojection residuals in one camera at the refined pose (seed 004
// Table 6.2, per marker): over its inlier observations (one per image it was detected
// and kept in), each with its 4 corners.
struct MarkerResiduals {
  int id = 0;
  int observations = 0;  // inlier observations
  int rejected = 0;      // observations rejected as outliers (not in the figures)
  double rms_px = 0.0;   // corner RMS (pixels); 0 when observations is 0
  double max_px = 0.0;   // largest corner error (pixels); 0 when observations is 0
};

struct CameraExtrinsics {
  std::string name;
  bool ok = false;  // false: `failure` says why; cam_from_box is meaningless
  std::string failure;
  Rigid3d cam_from_box;
  // Per-corner reprojection errors of the inlier observations at the refined pose
  // (seed 004 Table 6.2).
  ErrorStats stats;
  double pnp_rms_px = 0.0;        // corner RMS after the robust PnP alone
  int images = 0;                 // images given
  int images_with_markers = 0;    // images with at least one known marker
  int num_detections = 0;         // all detections, known or not
  int num_markers = 0;            // inlier marker observations used
  int num_distinct_markers = 0;   // distinct ids among them
  int unknown_id_detections = 0;  // detections whose id the map lacks (ignored)
  std::vector<int> unknown_ids;   // those ids, ascending, each once
  int outlier_detections = 0;     // known ids rejected as outliers
  std::vector<MarkerResiduals> markers;  // per box-map id it detected, ascending id
};

struct ExtrinsicsSummary {
  std::vector<CameraExtrinsics> cameras;  // in input order
  int iterations = 0;                     // Ceres iterations of the joint refinement
  bool converged = false;
};

ExtrinsicsSummary LocateCameras(const std::vector<CameraMarkerViews>& cameras,
                                const MarkerMap& box, const ExtrinsicsOptions& options);

}  // namespace hoikit
