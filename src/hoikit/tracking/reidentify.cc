#include "hoikit/tracking/reidentify.h"

#include <cmath>
#include <limits>
#include <map>

namespace hoikit {

ReidentifyResult ReidentifyMarkers(const Rig& rig, const StepDetections& detections,
                                   const MarkerMap& map, const Rigid3d& box_from_ref,
                                   const Rigid3d& ref_from_body, double max_rms_px) {
  ReidentifyResult result;
  const double max_sq = 4.0 * max_rms_px * max_rms_px;  // summed over the 4 corners
  for (std::size_t i = 0; i < rig.cameras.size() && i < detections.cameras.size(); ++i) {
    if (!detections.cameras[i].has_value()) continue;
    const RigCamera& camera = rig.cameras[i];
    const Rigid3d cam_from_body = camera.cam_from_rig * box_from_ref * ref_from_body;
    // Projected corners of every marker in front of the camera.
    std::vector<const Marker*> markers;
    std::vector<std::array<Eigen::Vector2d, 4>> projected;
    for (const Marker& m : map) {
      std::array<Eigen::Vector2d, 4> px;
      bool front = true;
      for (int k = 0; k < 4 && front; ++k) {
        const Eigen::Vector3d x = cam_from_body * m.corners_in_body[k];
        front = x.z() > 1e-6;
        if (front) px[k] = camera.camera.ImgFromCam(x);
      }
      if (!front) continue;
      markers.push_back(&m);
      projected.push_back(px);
    }
    // Best (detection, rotation) per marker.
    struct Match {
      double sq = std::numeric_limits<double>::infinity();
      const MarkerDetection* detection = nullptr;
      int rotation = 0;
    };
    std::vector<Match> best(markers.size());
    for (const MarkerDetection& d : *detections.cameras[i]) {
      for (std::size_t m = 0; m < markers.size(); ++m) {
        for (int r = 0; r < 4; ++r) {
          double sq = 0.0;
          for (int k = 0; k < 4; ++k) {
            sq += (d.corners_px[(k + r) % 4] - projected[m][k]).squaredNorm();
          }
          if (sq < best[m].sq) best[m] = {sq, &d, r};
        }
      }
    }
    BodyView& view = result.views.emplace_back();
    view.camera = camera.name;
    view.intrinsics = camera.camera;
    view.cam_from_ref = camera.cam_from_rig * box_from_ref;
    for (std::size_t m = 0; m < markers.size(); ++m) {
      if (best[m].detection == nullptr || !(best[m].sq < max_sq)) continue;
      MarkerCorrespondence& c = view.markers.emplace_back();
      c.id = markers[m]->id;
      c.corners_in_world = markers[m]->corners_in_body;
      for (int k = 0; k < 4; ++k) {
        c.corners_px[k] = best[m].detection->corners_px[(k + best[m].rotation) % 4];
        c.corner_sigma_px[k] =
            best[m].detection->corner_sigma_px[(k + best[m].rotation) % 4];
      }
      result.reidentified += best[m].detection->id != c.id || best[m].rotation != 0;
    }
  }
  return result;
}

}  // namespace hoikit
