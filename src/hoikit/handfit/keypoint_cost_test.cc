#include "hoikit/handfit/keypoint_cost.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/testing/hand_fit_scene.h"

namespace hoikit {
namespace {

constexpr int kParameters = 3 + kMeshHandPoseDims + kFitShape + 3;
using Parameters = Eigen::Matrix<double, kParameters, 1>;

// The uncompressed residuals, written plainly from Eq. 6 and 7 (the reference): every
// used 2D keypoint (pixels / sigma, weighted by sqrt(score)) and 3D keypoint (metres /
// sigma), each under the Cauchy loss r -> r sqrt(rho(|r|^2) / |r|^2).
Eigen::VectorXd FullResiduals(const HandKeypointTerms& t, const Parameters& x) {
  HandMeshParameters p;
  p.global_rotation = x.head<3>();
  p.hand_pose = x.segment(3, t.space.hand_pose_size());
  p.shape = x.segment<kFitShape>(48);
  p.translation = x.tail<3>();
  const PosedHandMesh mesh = PoseHandMesh(*t.model, t.space, p);
  std::vector<double> r;
  const auto push = [&r](Eigen::VectorXd v, double cauchy) {
    const double s = v.squaredNorm();
    if (cauchy > 0.0 && s >= 1e-12) {
      v *= std::sqrt(cauchy * cauchy * std::log(1.0 + s / (cauchy * cauchy)) / s);
    }
    for (const double value : v) r.push_back(value);
  };
  for (std::size_t j = 0; j < t.frame->observations.size(); ++j) {
    if (!(*t.use_2d)[j]) continue;
    const FitObservation& o = t.frame->observations[j];
    const FitCamera& c = (*t.cameras)[o.camera];
    const Eigen::Vector3d q = c.rotation * mesh.keypoints[o.keypoint] + c.translation;
    const double w = std::sqrt(o.score) / t.sigma_px;
    push(Eigen::Vector2d(w * c.fx * (q.x() / q.z() - o.normalised.x()),
                         w * c.fy * (q.y() / q.z() - o.normalised.y())),
         t.cauchy_2d);
  }
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    if (!(*t.use_3d)[k]) continue;
    push((mesh.keypoints[k] - *t.frame->keypoints3d[k]) / t.sigma_3d_m, t.cauchy_3d);
  }
  return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}

// Cost, gradient and Gauss-Newton matrix of the compressed residuals against those of
// the full residuals (central differences), with gross errors under the Cauchy loss.
void ExpectSameLeastSquares(int pca_components) {
  testing::HandFitSceneOptions so;
  so.num_cameras = 4;
  so.num_frames = 1;
  so.gross_fraction = 0.2;
  const testing::HandFitScene scene = testing::MakeHandFitScene(so);
  const HandFitFrame& frame = scene.frames[0];
  std::vector<char> use_2d(frame.observations.size(), 1);
  use_2d[3] = use_2d[30] = 0;
  std::array<char, kNumHandKeypoints> use_3d;
  use_3d.fill(1);
  use_3d[7] = 0;
  HandKeypointTerms t;
  t.model = &scene.model;
  t.space.pca_components = pca_components;
  t.cameras = &scene.cameras;
  t.frame = &frame;
  t.use_2d = &use_2d;
  t.use_3d = &use_3d;
  const HandKeypointCost cost(t);

  // Near the truth, a little off.
  Parameters x = Parameters::Zero();
  x.head<3>() = scene.truth[0].global_rotation + Eigen::Vector3d(0.02, -0.01, 0.03);
  if (pca_components == 0) {
    x.segment<kMeshHandPoseDims>(3) = scene.truth[0].hand_pose;
  } else {
    x.segment(3, pca_components).setConstant(0.3);
  }
  x.segment<kFitShape>(48) = scene.shape;
  x.tail<3>() = scene.truth[0].translation + Eigen::Vector3d(0.002, 0.0, -0.003);

  const int n = cost.num_residuals();
  Eigen::VectorXd r(n), r_only(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j0(n, 3),
      j1(n, kMeshHandPoseDims), j2(n, kFitShape), j3(n, 3);
  const double* blocks[] = {x.data(), x.data() + 3, x.data() + 48, x.data() + 58};
  double* jacobians[] = {j0.data(), j1.data(), j2.data(), j3.data()};
  ASSERT_TRUE(cost.Evaluate(blocks, r.data(), jacobians));
  ASSERT_TRUE(cost.Evaluate(blocks, r_only.data(), nullptr));
  Eigen::MatrixXd jacobian(n, kParameters);
  jacobian << j0, j1, j2, j3;

  const Eigen::VectorXd full = FullResiduals(t, x);
  EXPECT_NEAR(r.squaredNorm(), full.squaredNorm(), 1e-9 * full.squaredNorm());
  EXPECT_NEAR(r_only.squaredNorm(), full.squaredNorm(), 1e-9 * full.squaredNorm());

  Eigen::MatrixXd full_jacobian(full.size(), kParameters);
  const double h = 1e-6;
  for (int i = 0; i < kParameters; ++i) {
    Parameters plus = x, minus = x;
    plus(i) += h;
    minus(i) -= h;
    full_jacobian.col(i) = (FullResiduals(t, plus) - FullResiduals(t, minus)) / (2.0 * h);
  }
  const Eigen::VectorXd gradient = jacobian.transpose() * r;
  const Eigen::VectorXd full_gradient = full_jacobian.transpose() * full;
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const Eigen::MatrixXd full_information = full_jacobian.transpose() * full_jacobian;
  EXPECT_LT((gradient - full_gradient).norm(), 1e-6 * full_gradient.norm());
  EXPECT_LT((information - full_information).norm(), 1e-6 * full_information.norm());
  // The PCA coefficients past pca_components have no effect.
  if (pca_components > 0) {
    EXPECT_EQ(j1.rightCols(kMeshHandPoseDims - pca_components).norm(), 0.0);
  }
}

TEST(HandKeypointCost, SameCostGradientAndGaussNewtonMatrixAsTheFullResiduals) {
  ExpectSameLeastSquares(0);
}

TEST(HandKeypointCost, SameWithPcaCoefficients) { ExpectSameLeastSquares(6); }

}  // namespace
}  // namespace hoikit
