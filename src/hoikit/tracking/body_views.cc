#include "hoikit/tracking/body_views.h"

namespace hoikit {

std::vector<BodyView> MakeBodyViews(const Rig& rig, const StepDetections& detections,
                                    const MarkerMap& map, const Rigid3d& box_from_ref) {
  std::vector<BodyView> views;
  for (std::size_t i = 0; i < rig.cameras.size() && i < detections.cameras.size(); ++i) {
    if (!detections.cameras[i].has_value()) continue;
    BodyView& view = views.emplace_back();
    view.camera = rig.cameras[i].name;
    view.intrinsics = rig.cameras[i].camera;
    view.cam_from_ref = rig.cameras[i].cam_from_rig * box_from_ref;
    for (const MarkerDetection& d : *detections.cameras[i]) {
      const Marker* marker = map.Find(d.id);
      if (marker == nullptr) continue;
      MarkerCorrespondence& c = view.markers.emplace_back();
      c.id = d.id;
      c.corners_in_world = marker->corners_in_body;
      c.corners_px = d.corners_px;
      c.corner_sigma_px = d.corner_sigma_px;
    }
  }
  return views;
}

int CountUnmatchedDetections(const StepDetections& detections,
                             const std::vector<const MarkerMap*>& maps) {
  int count = 0;
  for (const auto& camera : detections.cameras) {
    if (!camera.has_value()) continue;
    for (const MarkerDetection& d : *camera) {
      bool known = false;
      for (const MarkerMap* map : maps) known = known || map->Contains(d.id);
      count += !known;
    }
  }
  return count;
}

}  // namespace hoikit
