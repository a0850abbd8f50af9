// Projects the corners of one marker with a known pose into a camera and recovers that
// pose through hoikit::tracking (EstimateBodyPose); prints "consumer ok" when the
// translation comes back to 1e-6 m.
#include <cmath>
#include <cstdio>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/tracking/body_pose.h"

int main() {
  using hoikit::Rigid3d;
  const hoikit::Camera camera =
      hoikit::Camera::Pinhole(hoikit::CameraModel::kOpenCV, 1280, 960, 1000, 1000, 640, 480);
  const Rigid3d cam_from_body(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.02, -0.01, 0.5));
  hoikit::BodyView view;
  view.camera = "cam0";
  view.intrinsics = camera;
  const double h = 0.02;  // half a 40 mm marker, metres
  const Eigen::Vector3d corners[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  hoikit::MarkerCorrespondence marker;
  marker.id = 7;
  for (int k = 0; k < 4; ++k) {
    marker.corners_in_world[k] = corners[k];
    marker.corners_px[k] = camera.ImgFromCam(cam_from_body * corners[k]);
  }
  view.markers.push_back(marker);
  const hoikit::BodyPoseResult result = hoikit::EstimateBodyPose({view}, {}, {});
  const double error = (result.ref_from_body.translation - cam_from_body.translation).norm();
  std::printf("ok=%d translation error %.3g m\n", result.ok ? 1 : 0, error);
  if (!result.ok || !(error < 1e-6)) return 1;
  std::printf("consumer ok\n");
  return 0;
}
