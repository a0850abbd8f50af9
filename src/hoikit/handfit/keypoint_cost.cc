#include "hoikit/handfit/keypoint_cost.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "hoikit/hand/keypoint_jacobian.h"

namespace hoikit {
namespace {

constexpr int kFrameParameters = 3 + kMeshHandPoseDims + kFitShape + 3;  // 61
constexpr std::array<int, 4> kBlockSizes = {3, kMeshHandPoseDims, kFitShape, 3};
constexpr std::array<int, 4> kBlockStarts = {0, 3, 3 + kMeshHandPoseDims,
                                             3 + kMeshHandPoseDims + kFitShape};

// Row 3 k + i: coordinate i of keypoint k by the 61 parameters in block order.
using KeypointJacobian =
    Eigen::Matrix<double, kKeypointCoordinates, kFrameParameters, Eigen::RowMajor>;

// The Cauchy loss of the N-vector r in place (|r|^2 becomes rho(|r|^2)); returns the
// derivative of the new r by the old one.
template <int N>
Eigen::Matrix<double, N, N> CauchyInPlace(double scale, Eigen::Matrix<double, N, 1>& r) {
  const double s = r.squaredNorm();
  if (scale <= 0.0 || s < 1e-12) return Eigen::Matrix<double, N, N>::Identity();
  const double c2 = scale * scale;
  const double q = s / c2;
  const double log_term = std::log1p(q);
  const double phi = std::sqrt(log_term / q);  // sqrt(rho(s) / s)
  // d(rho(s) / s)/ds = (q / (1 + q) - log(1 + q)) / (c^2 q^2); its series below 1e-4.
  const double d_ratio = q < 1e-4 ? (-0.5 + 2.0 * q / 3.0 - 0.75 * q * q) / c2
                                  : (q / (1.0 + q) - log_term) / (c2 * q * q);
  const double d_phi = d_ratio / (2.0 * phi);
  const Eigen::Matrix<double, N, N> jacobian =
      phi * Eigen::Matrix<double, N, N>::Identity() + (2.0 * d_phi) * r * r.transpose();
  r *= phi;
  return jacobian;
}

// The Gauss-Newton pieces of one keypoint's residuals r (after the loss), with J_r their
// derivative by the keypoint: sum |r|^2, sum J_r^T r, sum J_r^T J_r.
struct KeypointSums {
  double cost = 0.0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();

  template <int N>
  void Add(const Eigen::Matrix<double, N, 1>& r, const Eigen::Matrix<double, N, 3>* d) {
    cost += r.squaredNorm();
    if (d == nullptr) return;
    gradient += d->transpose() * r;
    information += d->transpose() * *d;
  }
};

// The compressed residuals of one keypoint (see keypoint_cost.h): four values r~ and the
// 3 x 3 derivative D (the fourth row is zero) with D^T D = information, D^T r~ =
// gradient, |r~|^2 = cost.
void Compress(const KeypointSums& sums, double* r, Eigen::Matrix3d* d) {
  Eigen::Vector3d reduced = Eigen::Vector3d::Zero();
  const Eigen::LLT<Eigen::Matrix3d> llt(sums.information);
  const Eigen::Matrix3d lower = llt.matrixL();
  const double floor = 1e-12 * sums.information.trace();
  if (llt.info() == Eigen::Success && lower.diagonal().minCoeff() > 0.0 &&
      lower.diagonal().cwiseAbs2().minCoeff() > floor) {
    *d = lower.transpose();
    reduced = lower.triangularView<Eigen::Lower>().solve(sums.gradient);
  } else {
    // Rank-deficient (a keypoint seen by one camera only): D = Lambda^1/2 V^T over the
    // positive eigenvalues; the gradient lies in their span.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(sums.information);
    d->setZero();
    for (int i = 0; i < 3; ++i) {
      const double lambda = eigen.eigenvalues()(i);
      if (!(lambda > floor)) continue;
      const Eigen::Vector3d v = eigen.eigenvectors().col(i);
      d->row(i) = std::sqrt(lambda) * v.transpose();
      reduced(i) = v.dot(sums.gradient) / std::sqrt(lambda);
    }
  }
  for (int i = 0; i < 3; ++i) r[i] = reduced(i);
  r[3] = std::sqrt(std::max(0.0, sums.cost - reduced.squaredNorm()));
}

}  // namespace

HandKeypointCost::HandKeypointCost(const HandKeypointTerms& terms) : terms_(terms) {
  std::array<bool, kNumHandKeypoints> used{};
  if (terms_.use_2d) {
    for (std::size_t j = 0; j < terms_.frame->observations.size(); ++j) {
      if ((*terms_.use_2d)[j]) used[terms_.frame->observations[j].keypoint] = true;
    }
  }
  for (int k = 0; terms_.use_3d && k < kNumHandKeypoints; ++k) used[k] |= (*terms_.use_3d)[k] != 0;
  for (int k = 0; k < kNumHandKeypoints; ++k)
    if (used[k]) keypoints_.push_back(k);
  set_num_residuals(4 * static_cast<int>(keypoints_.size()));
  for (const int size : kBlockSizes) mutable_parameter_block_sizes()->push_back(size);
}

bool HandKeypointCost::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  const HandKeypointTerms& t = terms_;
  const HandMeshModel& model = *t.model;
  const double* shape = parameters[2];
  const double* translation = parameters[3];
  const Eigen::Matrix<double, kMeshFullPoseDims, 1> full =
      FullHandPose(model, t.space, parameters[0], parameters[1]);
  bool derivatives = false;
  for (int b = 0; jacobians != nullptr && b < 4; ++b) derivatives |= jacobians[b] != nullptr;

  std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints;
  KeypointJacobian g;
  if (!derivatives) {
    const PosedHandSkeleton<double> skeleton =
        PoseHandSkeleton(model, full.data(), shape, translation);
    keypoints = PosedHandKeypoints(model, skeleton, shape);
  } else {
    const HandKeypointDerivatives d =
        PosedHandKeypointDerivatives(model, full.data(), shape, translation);
    keypoints = d.keypoints;
    g.leftCols<3>() = d.d_full_pose.leftCols<3>();
    const auto d_hand = d.d_full_pose.rightCols<kMeshHandPoseDims>();
    if (t.space.pca_components == 0) {
      g.middleCols<kMeshHandPoseDims>(3) = d_hand;
    } else {
      // full(3 + i) = ... + sum_c pose_c components(c, i): by the chain rule.
      const int c = t.space.pca_components;
      g.middleCols<kMeshHandPoseDims>(3).setZero();
      g.middleCols(3, c) =
          d_hand * model.arrays().pca_components.topRows(c).transpose();
    }
    g.middleCols<kFitShape>(kBlockStarts[2]) = d.d_shape;
    g.rightCols<3>().setZero();
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      g.block<3, 3>(3 * k, kBlockStarts[3]).setIdentity();
    }
  }

  std::array<KeypointSums, kNumHandKeypoints> sums;
  if (t.use_2d) {
    for (std::size_t j = 0; j < t.frame->observations.size(); ++j) {
      if (!(*t.use_2d)[j]) continue;
      const FitObservation& o = t.frame->observations[j];
      const FitCamera& c = (*t.cameras)[o.camera];
      const Eigen::Vector3d x = c.rotation * keypoints[o.keypoint] + c.translation;
      const double w = std::sqrt(o.score) / t.sigma_px;
      const bool clamped = !(x.z() > 1e-3);
      const double z = clamped ? 1e-3 : x.z();
      Eigen::Vector2d r(w * c.fx * (x.x() / z - o.normalised.x()),
                        w * c.fy * (x.y() / z - o.normalised.y()));
      const Eigen::Matrix2d loss = CauchyInPlace<2>(t.cauchy_2d, r);
      Eigen::Matrix<double, 2, 3> d;
      if (derivatives) {
        Eigen::Matrix<double, 2, 3> projection;
        projection << w * c.fx / z, 0.0, clamped ? 0.0 : -w * c.fx * x.x() / (z * z),  //
            0.0, w * c.fy / z, clamped ? 0.0 : -w * c.fy * x.y() / (z * z);
        d = loss * projection * c.rotation;
      }
      sums[o.keypoint].Add<2>(r, derivatives ? &d : nullptr);
    }
  }
  if (t.use_3d) {
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      if (!(*t.use_3d)[k]) continue;
      Eigen::Vector3d r = (keypoints[k] - *t.frame->keypoints3d[k]) / t.sigma_3d_m;
      const Eigen::Matrix3d d = CauchyInPlace<3>(t.cauchy_3d, r) / t.sigma_3d_m;
      sums[k].Add<3>(r, derivatives ? &d : nullptr);
    }
  }
  const int n = num_residuals();
  for (std::size_t i = 0; i < keypoints_.size(); ++i) {
    const int k = keypoints_[i];
    double* r = residuals + 4 * i;
    if (!derivatives) {
      r[0] = r[1] = r[2] = 0.0;
      r[3] = std::sqrt(sums[k].cost);
      continue;
    }
    Eigen::Matrix3d d;
    Compress(sums[k], r, &d);
    const Eigen::Matrix<double, 3, kFrameParameters> rows = d * g.middleRows<3>(3 * k);
    for (int b = 0; b < 4; ++b) {
      if (jacobians[b] == nullptr) continue;
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
          block(jacobians[b], n, kBlockSizes[b]);
      block.middleRows<3>(4 * i) = rows.middleCols(kBlockStarts[b], kBlockSizes[b]);
      block.row(4 * i + 3).setZero();
    }
  }
  return true;
}

}  // namespace hoikit
