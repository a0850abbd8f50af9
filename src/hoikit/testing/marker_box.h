// A small synthetic acquisition box for the tracking tests and benchmarks: four
// cameras on the faces of a 0.5 m box looking at its centre, a 0.10 x 0.05 x 0.05 m
// object with two markers per face, four cube-like fingertips with markers on four
// faces, a rotation sequence about the box's y axis, and exact marker projections
// (with optional noise and corruption) for a chosen set of cameras. Header-only: the
// test that includes it links hoikit_tracking.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/geometry/look_at.h"
#include "hoikit/tracking/body_views.h"

namespace hoikit::testing {

inline Rig MakeTestRig() {
  Rig rig;
  const struct {
    const char* name;
    Eigen::Vector3d eye, up;
  } cams[] = {{"left", {-0.25, 0.0, 0.0}, {0, 0, 1}},
              {"right", {0.25, 0.0, 0.0}, {0, 0, 1}},
              {"top", {0.0, 0.0, 0.25}, {0, 1, 0}},
              {"front", {0.0, -0.25, 0.0}, {0, 0, 1}}};
  for (const auto& c : cams) {
    RigCamera& rc = rig.cameras.emplace_back();
    rc.name = c.name;
    rc.camera =
        Camera::Pinhole(CameraModel::kOpenCV, 1920, 1080, 1040.0, 1042.0, 963.5, 536.0);
    rc.camera.SetDistortion({-0.12, 0.03, 0.0004, -0.0003, 0.0});
    rc.cam_from_rig = CamFromWorldLookingAt(c.eye, Eigen::Vector3d::Zero(), c.up);
  }
  return rig;
}

// Marker of side `side` centred on the face with outward normal `n` at distance `d`
// from the origin, shifted in the face by `offset`.
inline Marker FaceMarker(int id, const std::string& part, const Eigen::Vector3d& n,
                         double d, const Eigen::Vector3d& offset, double side) {
  // Marker frame: z = n, y = any perpendicular "up", x = y cross z.
  const Eigen::Vector3d up =
      std::abs(n.z()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = (up - up.dot(n) * n).normalized();
  const Eigen::Vector3d x = y.cross(n);
  Eigen::Matrix3d r;
  r << x, y, n;
  Marker m;
  m.id = id;
  m.part = part;
  m.corners_in_body = SquareMarkerCorners(side, Rigid3d(r, n * d + offset));
  return m;
}

inline MarkerMap MakeObjectMarkers() {
  MarkerMap map;
  const Eigen::Vector3d half(0.05, 0.025, 0.025);
  int id = 100;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      // Two markers along the face's longer in-plane axis (x unless the face is ±x).
      const Eigen::Vector3d along = axis == 0 ? Eigen::Vector3d::UnitY() * 0.0125
                                              : Eigen::Vector3d::UnitX() * 0.025;
      const double side = axis == 0 ? 0.018 : 0.03;
      for (int j : {-1, 1}) map.Add(FaceMarker(id++, "", n, half[axis], j * along, side));
    }
  }
  return map;
}

inline const std::array<std::string, 4>& FingerNames() {
  static const std::array<std::string, 4> names = {"thumb", "index", "middle", "pinky"};
  return names;
}

// Cube fingertips of side 0.02 m, markers on the +x, -x, -y and -z faces.
inline MarkerMap MakeFingertipMarkers() {
  MarkerMap map;
  int id = 120;
  for (const std::string& finger : FingerNames()) {
    for (const Eigen::Vector3d& n :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0),
          Eigen::Vector3d(0, 0, -1)}) {
      map.Add(FaceMarker(id++, finger, n, 0.01, Eigen::Vector3d::Zero(), 0.014));
    }
  }
  return map;
}

// object_from_finger: thumb under the object (-z face), the others on +z; finger z
// points into the object; the cube's centre 12 mm (half side + 2 mm pad) off the face.
inline std::array<Rigid3d, 4> MakeObjectFromFinger() {
  std::array<Rigid3d, 4> poses;
  const double xs[4] = {0.0, 0.034, 0.0, -0.034};
  for (int f = 0; f < 4; ++f) {
    const double sz = f == 0 ? -1.0 : 1.0;  // which face
    const Eigen::Vector3d z(0, 0, -sz);     // into the object
    const Eigen::Vector3d y(0, 1, 0);
    Eigen::Matrix3d r;
    r << y.cross(z), y, z;
    r = r * Eigen::AngleAxisd(0.05 * f, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    poses[f] = Rigid3d(r, Eigen::Vector3d(xs[f], 0.002 * f, sz * (0.025 + 0.012)));
  }
  return poses;
}

inline Rigid3d BoxFromObject(int step, int steps) {
  const double angle = 2 * std::numbers::pi * step / steps;
  const Rigid3d hand_from_object(Eigen::Quaterniond(Eigen::AngleAxisd(
                                     0.012, Eigen::Vector3d(1, 2, 0.5).normalized())),
                                 Eigen::Vector3d(0.003, -0.02, 0.004));
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())),
                 Eigen::Vector3d::Zero()) *
         hand_from_object;
}

// Detections of `map`'s markers by `camera` with the body at cam_from_body: markers
// facing the camera (normal within 75 deg) and inside the image, corners with
// Gaussian noise of `sigma_px` per coordinate.
inline void ProjectMarkers(const RigCamera& camera, const Rigid3d& box_from_body,
                           const MarkerMap& map, double sigma_px, std::mt19937* rng,
                           std::vector<MarkerDetection>* out) {
  std::normal_distribution<double> noise(0.0, sigma_px);
  const Rigid3d cam_from_body = camera.cam_from_rig * box_from_body;
  for (const Marker& m : map) {
    const auto& c = m.corners_in_body;
    const Eigen::Vector3d n_body = (c[1] - c[0]).cross(c[3] - c[0]).normalized();
    // ArUco order is clockwise seen from the front; (c1-c0) x (c3-c0) points away.
    const Eigen::Vector3d n_cam = cam_from_body.rotation * (-n_body);
    const Eigen::Vector3d centre = cam_from_body * m.Center();
    if (n_cam.dot(-centre.normalized()) < std::cos(75.0 * std::numbers::pi / 180)) {
      continue;
    }
    MarkerDetection d;
    d.id = m.id;
    bool inside = true;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d x = cam_from_body * c[k];
      if (x.z() <= 0) inside = false;
      if (!inside) break;
      d.corners_px[k] =
          camera.camera.ImgFromCam(x) + Eigen::Vector2d(noise(*rng), noise(*rng));
      inside = camera.camera.IsInside(d.corners_px[k], 2.0);
    }
    if (inside) out->push_back(d);
  }
}

struct TestSequence {
  Rig rig;
  MarkerMap object_markers, fingertip_markers;
  std::vector<Rigid3d> box_from_object;
  std::array<Rigid3d, 4> object_from_finger;
  std::vector<StepDetections> steps;
};

// `cameras`: which rig cameras see anything (others still have an empty image).
inline TestSequence MakeTestSequence(int steps, double sigma_px, unsigned seed,
                                     std::vector<int> cameras = {0, 1, 2, 3}) {
  TestSequence s;
  s.rig = MakeTestRig();
  s.object_markers = MakeObjectMarkers();
  s.fingertip_markers = MakeFingertipMarkers();
  s.object_from_finger = MakeObjectFromFinger();
  std::mt19937 rng(seed);
  for (int k = 0; k < steps; ++k) {
    s.box_from_object.push_back(BoxFromObject(k, steps));
    StepDetections& d = s.steps.emplace_back();
    d.step = k;
    d.cameras.resize(s.rig.cameras.size());
    for (std::size_t i = 0; i < s.rig.cameras.size(); ++i) d.cameras[i].emplace();
    for (int i : cameras) {
      auto& out = *d.cameras[i];
      ProjectMarkers(s.rig.cameras[i], s.box_from_object[k], s.object_markers, sigma_px,
                     &rng, &out);
      for (int f = 0; f < 4; ++f) {
        ProjectMarkers(s.rig.cameras[i], s.box_from_object[k] * s.object_from_finger[f],
                       s.fingertip_markers.Part(FingerNames()[f]), sigma_px, &rng, &out);
      }
    }
  }
  return s;
}

}  // namespace hoikit::testing
