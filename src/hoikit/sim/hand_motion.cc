#include "hoikit/sim/hand_motion.h"

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/rotation.h"

namespace hoikit {
namespace {

constexpr int kHarmonics = 3;

struct Sinusoids {
  std::array<double, kHarmonics> amplitude, omega, phase;
  double operator()(double t) const {
    double sum = 0.0;
    for (int i = 0; i < kHarmonics; ++i)
      sum += amplitude[i] * std::sin(omega[i] * t + phase[i]);
    return sum;
  }
};

Sinusoids RandomSinusoids(Rng& random, double amplitude, double omega_lo,
                          double omega_hi) {
  Sinusoids s;
  for (int i = 0; i < kHarmonics; ++i) {
    s.amplitude[i] = amplitude * random.Uniform(0.5, 1.0) / (i + 1);
    s.omega[i] = random.Uniform(omega_lo, omega_hi) * (i + 1);
    s.phase[i] = random.Uniform(0.0, 2.0 * std::numbers::pi);
  }
  return s;
}

}  // namespace

void HandMotionOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandMotionOptions, wrist_speed, wrist_speed >= 0.0);
  HOIKIT_CHECK_OPTION(HandMotionOptions, extent, extent >= 0.0);
  const double forward_norm = forward.head<2>().norm();
  HOIKIT_CHECK_OPTION(HandMotionOptions, forward_norm, forward_norm > 0.0);
  HOIKIT_CHECK_OPTION(HandMotionOptions, shape_sigma, shape_sigma >= 0.0);
  HOIKIT_CHECK_OPTION(HandMotionOptions, close_max, close_max >= close_min);
}

namespace {

// The wrist's path and the hand's turning (drawn from `random` in this order: the
// position's sinusoids, then the turn's), scaled to the requested mean speed.
struct WristPath {
  std::array<Sinusoids, 3> position;
  std::array<Sinusoids, 3> turn;  // small rotations about x, y, z (radians)
  double scale = 0.0;
  Eigen::Matrix3d base;  // palm down (hand +z palmar = -z rig), fingers (+y) forward

  WristPath(Rng& random, const HandMotionOptions& options) {
    for (int axis = 0; axis < 3; ++axis) {
      position[axis] =
          RandomSinusoids(random, options.extent * (axis == 2 ? 0.5 : 1.0), 0.5, 1.2);
    }
    for (Sinusoids& s : turn) s = RandomSinusoids(random, 0.35, 0.3, 0.8);
    double length = 0.0, duration = 10.0;
    constexpr int kSteps = 2000;
    for (int i = 0; i < kSteps; ++i) {
      length += (Path(duration * (i + 1) / kSteps) - Path(duration * i / kSteps)).norm();
    }
    scale = length > 0.0 ? options.wrist_speed * duration / length : 0.0;
    const Eigen::Vector3d y = options.forward.normalized();
    const Eigen::Vector3d z = -Eigen::Vector3d::UnitZ();
    base << y.cross(z), y, z;
  }
  Eigen::Vector3d Path(double t) const {
    return Eigen::Vector3d(position[0](t), position[1](t), position[2](t));
  }
  Eigen::Vector3d Centre(const HandMotionOptions& options, double t) const {
    return options.centre + scale * Path(t);
  }
  Eigen::Matrix3d Rotation(double t) const {
    return base * (Eigen::AngleAxisd(turn[0](t), Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(turn[1](t), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(turn[2](t), Eigen::Vector3d::UnitZ()))
                      .toRotationMatrix();
  }
};

}  // namespace

std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> HandTrajectory(
    const HandMotionOptions& options, const std::vector<double>& times) {
  options.Check();
  Rng random = Rng::FromXorSeed(options.seed, options.side == HandSide::kLeft ? 11 : 12);
  const auto normal = [&random] { return random.NormalUnpaired(); };
  const HandShape shape = SubjectHandShape(random.Uniform(0.9, 1.1), 0.03, normal);
  const HandArticulation open = PresetArticulation(HandPosePreset::kOpen, 0.05, normal);
  const HandArticulation fist = PresetArticulation(HandPosePreset::kFist, 0.05, normal);
  const WristPath wrist(random, options);
  const double grasp_omega = random.Uniform(0.8, 1.6);
  const double grasp_phase = random.Uniform(0.0, 2.0 * std::numbers::pi);

  std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> out;
  out.reserve(times.size());
  for (const double t : times) {
    const double g = 0.5 - 0.5 * std::cos(grasp_omega * t + grasp_phase);
    HandArticulation a = open;
    for (int f = 0; f < 5; ++f) {
      a.abduction[f] = (1 - g) * open.abduction[f] + g * fist.abduction[f];
      for (int j = 0; j < 3; ++j) {
        a.flexion[f][j] = (1 - g) * open.flexion[f][j] + 0.8 * g * fist.flexion[f][j];
      }
    }
    const Eigen::Matrix3d rotation = wrist.Rotation(t);
    const Eigen::Vector3d centre = wrist.Centre(options, t);
    std::array<Eigen::Vector3d, kNumHandKeypoints> points =
        HandKeypointsInHand(shape, a, options.side);
    for (Eigen::Vector3d& p : points) p = centre + rotation * p;
    out.push_back(points);
  }
  return out;
}

MeshHandMotion MeshHandTrajectory(const HandMotionOptions& options,
                                  const HandMeshModel& model,
                                  const std::vector<double>& times) {
  options.Check();
  Rng random = Rng::FromXorSeed(options.seed, options.side == HandSide::kLeft ? 13 : 14);
  MeshHandMotion motion;
  motion.shape = Eigen::VectorXd::Zero(model.num_shape());
  for (int i = 0; i < motion.shape.size(); ++i) {
    motion.shape(i) = options.shape_sigma * random.NormalUnpaired();
  }
  const WristPath wrist(random, options);
  const double grasp_omega = random.Uniform(0.8, 1.6);
  const double grasp_phase = random.Uniform(0.0, 2.0 * std::numbers::pi);
  const int num_components = std::min(model.arrays().num_pca_components(), 4);
  std::vector<Sinusoids> synergies;  // components 1..3: spread, oppose, point (stand-in)
  for (int c = 1; c < num_components; ++c) {
    synergies.push_back(RandomSinusoids(random, 0.3, 0.4, 1.0));
  }
  // The palm centre at rest (mean pose, the subject's shape) and the wrist joint, about
  // which the model's global rotation turns.
  HandMeshParameters rest;
  rest.shape = motion.shape;
  const PosedHandMesh at_rest = PoseHandMesh(model, HandPoseSpace{}, rest);
  const Eigen::Vector3d palm = PalmCentre(at_rest.keypoints);
  const Eigen::Vector3d j0 = at_rest.joints[0];
  const HandMeshArrays& a = model.arrays();
  for (const double t : times) {
    const double g = 0.5 - 0.5 * std::cos(grasp_omega * t + grasp_phase);
    HandMeshParameters p;
    p.shape = motion.shape;
    const double closure = options.close_min + (options.close_max - options.close_min) * g;
    p.hand_pose = closure * a.pca_components.row(0).transpose();
    for (std::size_t c = 0; c < synergies.size(); ++c) {
      p.hand_pose += synergies[c](t) * a.pca_components.row(c + 1).transpose();
    }
    const Eigen::Matrix3d rotation = wrist.Rotation(t);
    p.global_rotation = AngleAxisFromRotation(rotation);
    // v -> R (v - J0) + J0 + transl puts the palm centre on the wrist path's centre.
    p.translation = wrist.Centre(options, t) - rotation * (palm - j0) - j0;
    motion.keypoints.push_back(PoseHandMesh(model, HandPoseSpace{}, p).keypoints);
    motion.parameters.push_back(std::move(p));
    motion.closure.push_back(closure);
  }
  return motion;
}

}  // namespace hoikit
