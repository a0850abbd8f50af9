// Umeyama alignment tested as mathematics: exact recovery of random similarities from
// noiseless points, error statistics with noise against the linearised prediction,
// reflections, planar and degenerate sets.
#include "hoikit/geometry/procrustes.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::MaxAbsDiff;
using testing::RandomRotation;
using testing::Uniform;

Sim3d RandomSim3(std::mt19937& rng) {
  Sim3d sim;
  sim.scale = std::exp(Uniform(rng, std::log(0.1), std::log(10.0)));
  sim.rotation = RandomRotation(rng);
  sim.translation =
      Eigen::Vector3d(Uniform(rng, -5, 5), Uniform(rng, -5, 5), Uniform(rng, -5, 5));
  return sim;
}

// n points uniform in the cube [-1, 1]^3 (metres).
Eigen::Matrix3Xd RandomPoints(std::mt19937& rng, int n) {
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      points(k, i) = Uniform(rng, -1, 1);
    }
  }
  return points;
}

Eigen::Matrix3Xd Apply(const Sim3d& sim, const Eigen::Matrix3Xd& points) {
  Eigen::Matrix3Xd out(3, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    out.col(i) = sim * Eigen::Vector3d(points.col(i));
  }
  return out;
}

TEST(AlignPoints, RecoversRandomSim3FromNoiselessPoints) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 3000; ++trial) {
    const Sim3d truth = RandomSim3(rng);
    const int n = 3 + trial % 40;
    const Eigen::Matrix3Xd source = RandomPoints(rng, n);
    const std::optional<Sim3d> fit = AlignPoints(source, Apply(truth, source));
    ASSERT_TRUE(fit.has_value());
    EXPECT_NEAR(fit->scale / truth.scale, 1.0, 1e-12);
    EXPECT_LT(MaxAbsDiff(fit->rotation, truth.rotation), 1e-12);
    EXPECT_LT(MaxAbsDiff(fit->translation, truth.translation), 1e-11);
    EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT(AlignmentRmsError(*fit, source, Apply(truth, source)), 1e-11);
  }
}

TEST(AlignPoints, RigidWithoutScale) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 1000; ++trial) {
    Sim3d truth = RandomSim3(rng);
    const Eigen::Matrix3Xd source = RandomPoints(rng, 10);
    // A rigid truth is recovered exactly; a scaled one keeps scale 1 and (by symmetry
    // of the Kabsch problem) the same rotation.
    const double true_scale = truth.scale;
    truth.scale = 1.0;
    const std::optional<Sim3d> rigid =
        AlignPoints(source, Apply(truth, source), {.estimate_scale = false});
    ASSERT_TRUE(rigid.has_value());
    EXPECT_EQ(rigid->scale, 1.0);
    EXPECT_LT(MaxAbsDiff(rigid->rotation, truth.rotation), 1e-12);
    EXPECT_LT(MaxAbsDiff(rigid->translation, truth.translation), 1e-11);
    truth.scale = true_scale;
    const std::optional<Sim3d> scaled =
        AlignPoints(source, Apply(truth, source), {.estimate_scale = false});
    ASSERT_TRUE(scaled.has_value());
    EXPECT_EQ(scaled->scale, 1.0);
    EXPECT_LT(MaxAbsDiff(scaled->rotation, truth.rotation), 1e-12);
  }
}

TEST(AlignPoints, MinimalAndFarFromOrigin) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 1000; ++trial) {
    const Sim3d truth = RandomSim3(rng);
    // Three points (the minimum), a metre apart, a kilometre from the origin.
    Eigen::Matrix3Xd source = RandomPoints(rng, 3);
    source.colwise() += Eigen::Vector3d(1000, -700, 300);
    const std::optional<Sim3d> fit = AlignPoints(source, Apply(truth, source));
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT(MaxAbsDiff(fit->rotation, truth.rotation), 1e-9);
    EXPECT_NEAR(fit->scale / truth.scale, 1.0, 1e-9);
    EXPECT_LT(AlignmentRmsError(*fit, source, Apply(truth, source)),
              1e-9 * truth.scale * 1000);
  }
}

TEST(AlignPoints, InverseMatchesReverseAlignment) {
  std::mt19937 rng(44);
  for (int trial = 0; trial < 500; ++trial) {
    const Sim3d truth = RandomSim3(rng);
    const Eigen::Matrix3Xd source = RandomPoints(rng, 8);
    const Eigen::Matrix3Xd target = Apply(truth, source);
    const Sim3d forward = AlignPoints(source, target).value();
    const Sim3d backward = AlignPoints(target, source).value();
    EXPECT_LT(MaxAbsDiff(forward.Inverse().ToMatrix4(), backward.ToMatrix4()), 1e-10);
    EXPECT_LT(MaxAbsDiff(forward.ToMatrix4() * backward.ToMatrix4(),
                         Eigen::Matrix4d::Identity()),
              1e-10);
  }
}

// Gaussian noise sigma on the target: the errors must match the linearised
// least-squares prediction, E|dtheta|^2 = sigma^2 / s^2 tr(M^-1) with
// M = sum_i (|x_i|^2 I - x_i x_i^T) over centred points, Var(s) = sigma^2 / sum |x_i|^2,
// and E[rss] = sigma^2 (3n - 7) for 7 parameters.
TEST(AlignPoints, NoiseGivesThePredictedAccuracy) {
  std::mt19937 rng(45);
  std::normal_distribution<double> noise(0.0, 1.0);
  constexpr double kSigma = 1e-3;  // metres
  constexpr int kPoints = 50;
  constexpr int kTrials = 1000;
  // Per trial, squared error / predicted variance has mean 1 (chi-square / dof).
  double angle_ratio = 0, scale_ratio = 0, rss = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Sim3d truth = RandomSim3(rng);
    const Eigen::Matrix3Xd source = RandomPoints(rng, kPoints);
    Eigen::Matrix3Xd target = Apply(truth, source);
    for (Eigen::Index i = 0; i < target.size(); ++i) {
      target(i) += kSigma * noise(rng);
    }
    const Sim3d fit = AlignPoints(source, target).value();

    const Eigen::Matrix3Xd centred = source.colwise() - source.rowwise().mean();
    const Eigen::Matrix3d m = centred.squaredNorm() * Eigen::Matrix3d::Identity() -
                              centred * centred.transpose();
    const double predicted_angle2 =
        kSigma * kSigma / (truth.scale * truth.scale) * m.inverse().trace();
    const double predicted_scale2 = kSigma * kSigma / centred.squaredNorm();
    angle_ratio += std::pow(RotationAngle(fit.rotation.transpose() * truth.rotation), 2) /
                   predicted_angle2;
    scale_ratio += std::pow(fit.scale - truth.scale, 2) / predicted_scale2;
    rss += std::pow(AlignmentRmsError(fit, source, target), 2) * kPoints;
  }
  angle_ratio /= kTrials;
  scale_ratio /= kTrials;
  RecordProperty("angle_ratio", std::to_string(angle_ratio));
  RecordProperty("scale_ratio", std::to_string(scale_ratio));
  // Standard deviations of the means: sqrt(2/3 / 1000) = 2.6 % for the angle (3 dof),
  // sqrt(2 / 1000) = 4.5 % for the scale; the bands are > 3 sigma.
  EXPECT_NEAR(angle_ratio, 1.0, 0.10);
  EXPECT_NEAR(scale_ratio, 1.0, 0.15);
  EXPECT_NEAR(rss / (kTrials * kSigma * kSigma * (3 * kPoints - 7)), 1.0, 0.05);
}

TEST(AlignPoints, MirroredSetFitsExactlyOnlyWithReflection) {
  std::mt19937 rng(46);
  for (int trial = 0; trial < 1000; ++trial) {
    Sim3d truth = RandomSim3(rng);
    truth.rotation = truth.rotation * Eigen::Vector3d(1, 1, -1).asDiagonal();  // det -1
    const Eigen::Matrix3Xd source = RandomPoints(rng, 12);
    const Eigen::Matrix3Xd target = Apply(truth, source);

    const Sim3d mirrored =
        AlignPoints(source, target, {.allow_reflection = true}).value();
    EXPECT_NEAR(mirrored.rotation.determinant(), -1.0, 1e-12);
    EXPECT_LT(MaxAbsDiff(mirrored.rotation, truth.rotation), 1e-12);
    EXPECT_NEAR(mirrored.scale / truth.scale, 1.0, 1e-12);
    EXPECT_LT(AlignmentRmsError(mirrored, source, target), 1e-11);

    const Sim3d proper = AlignPoints(source, target).value();
    EXPECT_NEAR(proper.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT(MaxAbsDiff(proper.rotation * proper.rotation.transpose(),
                         Eigen::Matrix3d::Identity()),
              1e-12);
    // A cube of points cannot be mirrored by a rotation: the residual stays large.
    EXPECT_GT(AlignmentRmsError(proper, source, target), 0.05 * truth.scale);
  }
}

// A planar set and its mirror image differ by a proper rotation (a half turn about an
// in-plane axis), so both options fit exactly and return det +1.
TEST(AlignPoints, PlanarSetsNeverNeedReflection) {
  std::mt19937 rng(47);
  for (int trial = 0; trial < 1000; ++trial) {
    Sim3d truth = RandomSim3(rng);
    if (trial % 2 == 1) {
      truth.rotation *= Eigen::Vector3d(-1, 1, 1).asDiagonal();
    }
    Eigen::Matrix3Xd source = RandomPoints(rng, 6);
    source.row(2).setZero();  // in the plane z = 0
    const Eigen::Matrix3Xd target = Apply(truth, source);
    for (const bool allow : {false, true}) {
      const Sim3d fit = AlignPoints(source, target, {.allow_reflection = allow}).value();
      EXPECT_NEAR(fit.rotation.determinant(), 1.0, 1e-12);
      EXPECT_LT(AlignmentRmsError(fit, source, target), 1e-11);
      EXPECT_NEAR(fit.scale / truth.scale, 1.0, 1e-12);
    }
  }
}

TEST(AlignPoints, DegenerateSetsGiveNullopt) {
  std::mt19937 rng(48);
  const Sim3d truth = RandomSim3(rng);
  for (const int n : {0, 1, 2}) {
    const Eigen::Matrix3Xd source = RandomPoints(rng, n);
    EXPECT_FALSE(AlignPoints(source, Apply(truth, source)).has_value()) << n;
  }
  // All coincident.
  const Eigen::Matrix3Xd same = Eigen::Vector3d(0.3, 0.2, 0.1).replicate(1, 10);
  EXPECT_FALSE(AlignPoints(same, Apply(truth, same)).has_value());
  // Collinear: the rotation about the line is free.
  Eigen::Matrix3Xd line(3, 10);
  for (int i = 0; i < 10; ++i) {
    line.col(i) = Eigen::Vector3d(1, 2, 3) * (0.1 * i) + Eigen::Vector3d(5, 0, 0);
  }
  EXPECT_FALSE(AlignPoints(line, Apply(truth, line)).has_value());
  EXPECT_FALSE(AlignPoints(line, Apply(truth, line),
                           {.estimate_scale = false, .allow_reflection = true})
                   .has_value());
  // Target collapsed to one point.
  const Eigen::Matrix3Xd source = RandomPoints(rng, 10);
  EXPECT_FALSE(AlignPoints(source, same).has_value());
}

TEST(AlignPoints, MisuseAndBadData) {
  std::mt19937 rng(49);
  const Eigen::Matrix3Xd source = RandomPoints(rng, 5);
  try {
    AlignPoints(source, RandomPoints(rng, 4));
    FAIL() << "sizes differ";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInternal);
  }
  Eigen::Matrix3Xd nan = source;
  nan(1, 3) = std::numeric_limits<double>::quiet_NaN();
  try {
    AlignPoints(source, nan);
    FAIL() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
  EXPECT_NO_THROW(AlignmentOptions{}.Check());
}

}  // namespace
}  // namespace hoikit
