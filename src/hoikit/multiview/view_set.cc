#include "hoikit/multiview/view_set.h"

#include "hoikit/camera/camera_models.h"

namespace hoikit {

ViewSet ViewSet::FromRig(const Rig& rig) {
  ViewSet set;
  set.views.reserve(rig.cameras.size());
  for (const RigCamera& rig_camera : rig.cameras) {
    View view;
    view.name = rig_camera.name;
    view.camera = rig_camera.camera;
    view.rotation = rig_camera.cam_from_rig.RotationMatrix();
    view.translation = rig_camera.cam_from_rig.translation;
    view.cam_from_rig.leftCols<3>() = view.rotation;
    view.cam_from_rig.col(3) = view.translation;
    view.center_in_rig = -view.rotation.transpose() * view.translation;
    set.views.push_back(std::move(view));
  }
  return set;
}

int ViewSet::Find(const std::string& name) const {
  for (int i = 0; i < size(); ++i) {
    if (views[i].name == name) return i;
  }
  return -1;
}

bool ProjectToView(const View& view, const Eigen::Vector3d& point_in_rig,
                   Eigen::Vector2d* pixel, double min_depth) {
  const Eigen::Vector3d x_in_cam = view.rotation * point_in_rig + view.translation;
  if (!(x_in_cam.z() > min_depth)) return false;
  ImgFromCamWithModel(view.camera.model, view.camera.params.data(), x_in_cam.data(),
                      pixel->data());
  return true;
}

}  // namespace hoikit
