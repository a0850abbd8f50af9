#include "hoikit/hand/hand_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hoikit/hand/finger_keypoints.h"

namespace hoikit {
namespace {

}  // namespace

HandShape AverageHandShape() {
  HandShape shape;
  for (auto& p : shape.rest) p.setZero();
  // Joint centres, millimetres, right hand, wrist origin. The MCPs form the transverse
  // metacarpal arch: the middle and ring MCPs sit a few millimetres dorsal (-z).
  shape.rest[kWrist] = {0, 0, 0};
  shape.rest[kThumbCmc] = {21, 27, 8};
  shape.rest[kIndexMcp] = {24, 84, 2};
  shape.rest[kMiddleMcp] = {3, 88, -3};
  shape.rest[kRingMcp] = {-16, 81, -2};
  shape.rest[kPinkyMcp] = {-32, 71, 3};
  for (auto& p : shape.rest) p *= 1e-3;
  shape.segment = {{{0.045, 0.032, 0.028},
                    {0.040, 0.024, 0.021},
                    {0.045, 0.028, 0.022},
                    {0.042, 0.027, 0.022},
                    {0.033, 0.019, 0.020}}};
  return shape;
}

HandShape SubjectHandShape(double size, double bone_jitter,
                           const std::function<double()>& normal) {
  const auto jitter = [&](const std::function<double()>& n) { return bone_jitter * n(); };
  HandShape shape = AverageHandShape();
  shape.size = size;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    // Each palm point moves by the jitter relative to its distance from the wrist.
    const double r = shape.rest[i].norm();
    shape.rest[i] *= size;
    if (r > 0) {
      const double jx = jitter(normal);  // separate statements: argument order is
      const double jy = jitter(normal);  // unspecified, the sequence must not be
      const double jz = jitter(normal);
      shape.rest[i] += size * r * Eigen::Vector3d(jx, jy, jz);
    }
  }
  for (auto& finger : shape.segment) {
    for (double& length : finger) length *= size * (1.0 + jitter(normal));
  }
  return shape;
}

HandArticulation PresetArticulation(HandPosePreset preset, double jitter,
                                    const std::function<double()>& normal) {
  HandArticulation a;
  // Fingers fan out slightly: index towards the thumb, pinky away.
  a.abduction = {0.0, 0.12, 0.0, -0.10, -0.22};
  switch (preset) {
    case HandPosePreset::kOpen:
      break;
    case HandPosePreset::kRelaxed:
      a.flexion = {{{0.2, 0.2, 0.2},
                    {0.3, 0.4, 0.2},
                    {0.3, 0.4, 0.2},
                    {0.35, 0.45, 0.25},
                    {0.4, 0.5, 0.3}}};
      break;
    case HandPosePreset::kFist:
      a.abduction = {0.3, 0.02, 0.0, -0.02, -0.05};
      a.flexion = {{{0.6, 0.6, 0.7},
                    {1.5, 1.7, 1.0},
                    {1.5, 1.7, 1.0},
                    {1.5, 1.7, 1.0},
                    {1.5, 1.7, 1.0}}};
      break;
    case HandPosePreset::kPointing:
      a.abduction = {0.3, 0.05, 0.0, -0.02, -0.05};
      a.flexion = {{{0.6, 0.6, 0.7},
                    {0.05, 0.05, 0.05},
                    {1.5, 1.7, 1.0},
                    {1.5, 1.7, 1.0},
                    {1.5, 1.7, 1.0}}};
      break;
  }
  for (int f = 0; f < 5; ++f) {
    a.abduction[f] += jitter * normal();
    for (double& q : a.flexion[f]) q = std::max(-0.1, q + jitter * normal());
  }
  return a;
}

std::array<Eigen::Vector3d, kNumHandKeypoints> HandKeypointsInHand(
    const HandShape& shape, const HandArticulation& articulation, HandSide side) {
  std::array<Eigen::Vector3d, kNumHandKeypoints> p;
  for (int i : kPalmKeypoints) p[i] = shape.rest[i];
  p[kThumbCmc] = shape.rest[kThumbCmc];
  const Eigen::Vector3d palmar = Eigen::Vector3d::UnitZ();
  for (int f = 0; f < 5; ++f) {
    const int base = kFingerBaseKeypoint[f];
    // In-plane direction of the finger's proximal segment: for the fingers along the
    // metacarpal (wrist → MCP) turned by the abduction; the thumb leaves the CMC at
    // about 50° towards the radial side and 35° out of the palm (rest opposition).
    Eigen::Vector3d u, lateral;
    if (f == 0) {
      u = Eigen::Vector3d(std::sin(0.9), std::cos(0.9), 0.0);
      u = Eigen::AngleAxisd(-0.6, Eigen::Vector3d(-u.y(), u.x(), 0.0)) * u;
      u = Eigen::AngleAxisd(articulation.abduction[0], palmar) * u;
      // The thumb flexes across the palm: about an axis tilted from the palm normal.
      lateral = u.cross(Eigen::Vector3d(-0.5, 0.0, 1.0).normalized()).normalized();
    } else {
      u = (shape.rest[base] - shape.rest[kWrist]).normalized();
      u = Eigen::AngleAxisd(-articulation.abduction[f], palmar) * u;
      lateral = u.cross(palmar).normalized();
    }
    // A planar chain: each flexion rotates the remaining segments about `lateral`
    // (towards the palm).
    Eigen::Vector3d joint = p[base];
    double cumulative = 0.0;
    for (int s = 0; s < 3; ++s) {
      cumulative += articulation.flexion[f][s];
      const Eigen::Vector3d dir = Eigen::AngleAxisd(cumulative, lateral) * u;
      joint += shape.segment[f][s] * dir;
      p[base + 1 + s] = joint;
    }
  }
  const Eigen::Vector3d centre = PalmCentre(p);
  for (auto& x : p) {
    x -= centre;
    if (side == HandSide::kLeft) x.x() = -x.x();
  }
  return p;
}

Eigen::Vector3d PalmCentre(const std::array<Eigen::Vector3d, kNumHandKeypoints>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i : kPalmKeypoints) c += points[i];
  return c / static_cast<double>(kPalmKeypoints.size());
}

}  // namespace hoikit
