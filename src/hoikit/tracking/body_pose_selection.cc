#include "hoikit/tracking/body_pose_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hoikit/core/median.h"

namespace hoikit {
namespace {

// Angle between the marker's normal and the ray from the camera to its centre,
// degrees; 90 when it faces away or a corner is behind the camera.
double ObliquityDeg(const Rigid3d& cam_from_body, const MarkerCorrespondence& c) {
  std::array<Eigen::Vector3d, 4> x;
  for (int k = 0; k < 4; ++k) {
    x[k] = cam_from_body * c.corners_in_world[k];
    if (x[k].z() <= 1e-9) return 90.0;
  }
  const Eigen::Vector3d normal = (x[2] - x[0]).cross(x[3] - x[1]);
  const Eigen::Vector3d centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  if (normal.norm() < 1e-15 || centre.norm() < 1e-15) return 90.0;
  const double c_angle = std::abs(normal.normalized().dot(centre.normalized()));
  return std::acos(std::min(1.0, c_angle)) * 180.0 / std::numbers::pi;
}

}  // namespace

double MarkerRmsAtPose(const BodyView& view, const Rigid3d& ref_from_body,
                       const MarkerCorrespondence& c) {
  return MarkerRmsPx(view.intrinsics, view.cam_from_ref * ref_from_body, c);
}

double CornerSigmaPx(const MarkerCorrespondence& c, int k,
                     const BodyPoseOptions& options) {
  const double s =
      c.corner_sigma_px[k] > 0.0 ? c.corner_sigma_px[k] : options.default_corner_sigma_px;
  return std::hypot(s, options.corner_sigma_floor_px);
}

double CornerErrorPx(const BodyView& view, const Rigid3d& cam_from_body,
                     const MarkerCorrespondence& c, int k) {
  const Eigen::Vector3d x = cam_from_body * c.corners_in_world[k];
  if (x.z() <= 1e-9) return std::numeric_limits<double>::infinity();
  return (view.intrinsics.ImgFromCam(x) - c.corners_px[k]).norm();
}

BodyPoseSelection SelectAgreeingMarkers(const std::vector<BodyView>& views,
                                        const Rigid3d& ref_from_body, double threshold_px) {
  BodyPoseSelection sel;
  sel.marker.resize(views.size());
  sel.corner.resize(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (const MarkerCorrespondence& c : views[v].markers) {
      const bool in = MarkerRmsAtPose(views[v], ref_from_body, c) < threshold_px;
      sel.marker[v].push_back(in);
      sel.corner[v].push_back({in, in, in, in});
      sel.markers += in;
    }
  }
  return sel;
}

BodyPoseSelection ReselectObservations(const std::vector<BodyView>& views,
                                       const Rigid3d& ref_from_body,
                                       const BodyPoseOptions& options) {
  BodyPoseSelection sel;
  sel.marker.resize(views.size());
  sel.corner.resize(views.size());
  // Markers: at least two corners within outlier_px, then the obliquity rule.
  std::vector<std::vector<bool>> oblique(views.size());
  int kept = 0, kept_not_oblique = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * ref_from_body;
    for (const MarkerCorrespondence& c : views[v].markers) {
      int close = 0;
      for (int k = 0; k < 4; ++k) {
        close += CornerErrorPx(views[v], cam_from_body, c, k) < options.outlier_px;
      }
      const bool in = close >= 2;
      const bool too_oblique = ObliquityDeg(cam_from_body, c) > options.max_obliquity_deg;
      sel.marker[v].push_back(in);
      oblique[v].push_back(too_oblique);
      kept += in;
      kept_not_oblique += in && !too_oblique;
    }
  }
  if (kept_not_oblique > 0) {
    for (std::size_t v = 0; v < views.size(); ++v) {
      for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
        if (sel.marker[v][m] && oblique[v][m]) {
          sel.marker[v][m] = false;
          ++sel.oblique;
        }
      }
    }
  }
  // Corners: whitened error against the robust scale of them all.
  std::vector<double> whitened;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * ref_from_body;
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!sel.marker[v][m]) continue;
      const MarkerCorrespondence& c = views[v].markers[m];
      for (int k = 0; k < 4; ++k) {
        whitened.push_back(CornerErrorPx(views[v], cam_from_body, c, k) /
                           CornerSigmaPx(c, k, options));
      }
    }
  }
  double scale = 1.0;
  if (!whitened.empty()) {
    scale = std::max(1.0, UpperMedian(whitened) / 1.1774);  // Rayleigh median
  }
  const double limit = options.outlier_sigmas * scale;
  std::size_t i = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      std::array<bool, 4> corners{false, false, false, false};
      if (sel.marker[v][m]) {
        int any = 0;
        for (int k = 0; k < 4; ++k) any += corners[k] = whitened[i++] <= limit;
        sel.marker[v][m] = any > 0;
      }
      sel.corner[v].push_back(corners);
      sel.markers += sel.marker[v][m];
    }
  }
  return sel;
}

}  // namespace hoikit
