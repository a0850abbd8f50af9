#include "hoikit/sim/hand_motion.h"

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"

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
}

std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> HandTrajectory(
    const HandMotionOptions& options, const std::vector<double>& times) {
  options.Check();
  Rng random = Rng::FromXorSeed(options.seed, options.side == HandSide::kLeft ? 11 : 12);
  const auto normal = [&random] { return random.NormalUnpaired(); };
  const HandShape shape = SubjectHandShape(random.Uniform(0.9, 1.1), 0.03, normal);
  const HandArticulation open = PresetArticulation(HandPosePreset::kOpen, 0.05, normal);
  const HandArticulation fist = PresetArticulation(HandPosePreset::kFist, 0.05, normal);
  std::array<Sinusoids, 3> position;
  for (int axis = 0; axis < 3; ++axis) {
    position[axis] =
        RandomSinusoids(random, options.extent * (axis == 2 ? 0.5 : 1.0), 0.5, 1.2);
  }
  std::array<Sinusoids, 3> turn;  // small rotations about x, y, z (radians)
  for (Sinusoids& s : turn) s = RandomSinusoids(random, 0.35, 0.3, 0.8);
  const double grasp_omega = random.Uniform(0.8, 1.6);
  const double grasp_phase = random.Uniform(0.0, 2.0 * std::numbers::pi);

  // Scale the path to the requested mean speed (finite differences on a fine grid).
  const auto path = [&](double t) {
    return Eigen::Vector3d(position[0](t), position[1](t), position[2](t));
  };
  double length = 0.0, duration = 10.0;
  constexpr int kSteps = 2000;
  for (int i = 0; i < kSteps; ++i) {
    length += (path(duration * (i + 1) / kSteps) - path(duration * i / kSteps)).norm();
  }
  const double scale = length > 0.0 ? options.wrist_speed * duration / length : 0.0;

  // Base orientation: palm down (hand +z palmar = -z rig), fingers (+y) forward.
  const Eigen::Vector3d y = options.forward.normalized();
  const Eigen::Vector3d z = -Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d base;
  base << y.cross(z), y, z;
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
    const Eigen::Matrix3d rotation =
        base * (Eigen::AngleAxisd(turn[0](t), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(turn[1](t), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(turn[2](t), Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
    const Eigen::Vector3d centre = options.centre + scale * path(t);
    std::array<Eigen::Vector3d, kNumHandKeypoints> points =
        HandKeypointsInHand(shape, a, options.side);
    for (Eigen::Vector3d& p : points) p = centre + rotation * p;
    out.push_back(points);
  }
  return out;
}

}  // namespace hoikit
