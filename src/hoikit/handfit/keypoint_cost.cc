#include "hoikit/handfit/keypoint_cost.h"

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

// Residual rows `rows` (N x 3 by the keypoint) through the keypoint's Jacobian into
// Ceres' row-major blocks, starting at residual `first`.
template <int N>
void WriteJacobian(const Eigen::Matrix<double, N, 3>& rows, const KeypointJacobian& g,
                   int keypoint, int first, int num_residuals, double** jacobians) {
  const Eigen::Matrix<double, N, kFrameParameters> full =
      rows * g.middleRows<3>(3 * keypoint);
  for (int b = 0; b < 4; ++b) {
    if (jacobians[b] == nullptr) continue;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        block(jacobians[b], num_residuals, kBlockSizes[b]);
    block.middleRows<N>(first) = full.middleCols(kBlockStarts[b], kBlockSizes[b]);
  }
}

}  // namespace

int HandKeypointTerms::NumResiduals() const {
  int n = 0;
  if (use_2d)
    for (const char used : *use_2d) n += used ? 2 : 0;
  if (use_3d)
    for (const char used : *use_3d) n += used ? 3 : 0;
  return n;
}

HandKeypointCost::HandKeypointCost(const HandKeypointTerms& terms) : terms_(terms) {
  set_num_residuals(terms_.NumResiduals());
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

  const int n = num_residuals();
  int row = 0;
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
      residuals[row] = r.x();
      residuals[row + 1] = r.y();
      if (derivatives) {
        Eigen::Matrix<double, 2, 3> projection;
        projection << w * c.fx / z, 0.0, clamped ? 0.0 : -w * c.fx * x.x() / (z * z),  //
            0.0, w * c.fy / z, clamped ? 0.0 : -w * c.fy * x.y() / (z * z);
        const Eigen::Matrix<double, 2, 3> rows = loss * projection * c.rotation;
        WriteJacobian<2>(rows, g, o.keypoint, row, n, jacobians);
      }
      row += 2;
    }
  }
  if (t.use_3d) {
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      if (!(*t.use_3d)[k]) continue;
      Eigen::Vector3d r = (keypoints[k] - *t.frame->keypoints3d[k]) / t.sigma_3d_m;
      const Eigen::Matrix3d loss = CauchyInPlace<3>(t.cauchy_3d, r);
      for (int i = 0; i < 3; ++i) residuals[row + i] = r(i);
      if (derivatives) {
        const Eigen::Matrix3d rows = loss / t.sigma_3d_m;
        WriteJacobian<3>(rows, g, k, row, n, jacobians);
      }
      row += 3;
    }
  }
  return true;
}

}  // namespace hoikit
