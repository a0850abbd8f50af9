#include "hoikit/hand/keypoint_jacobian.h"

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/geometry/rotation_autodiff.h"
#include "hoikit/hand/mesh_skinning.h"

namespace hoikit {
namespace {

using Matrix3dRow = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return m;
}

// Jl(theta) = I + (1 - cos a) / a^2 K + (a - sin a) / a^3 K^2, K = [theta]x, a = |theta|:
// dR(theta)/dtheta_m = [Jl(theta) e_m]x R(theta). (1 - cos a) is written 2 sin^2(a/2),
// which keeps its precision for small a; below a = 1e-4 the series (error < 1e-18).
Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& theta) {
  const double a2 = theta.squaredNorm();
  double c1, c2;
  if (a2 < 1e-8) {
    c1 = 0.5 - a2 / 24.0;
    c2 = 1.0 / 6.0 - a2 / 120.0;
  } else {
    const double a = std::sqrt(a2);
    const double s = std::sin(0.5 * a);
    c1 = 2.0 * s * s / a2;
    c2 = (a - std::sin(a)) / (a2 * a);
  }
  const Eigen::Matrix3d k = Skew(theta);
  return Eigen::Matrix3d::Identity() + c1 * k + c2 * k * k;
}

}  // namespace

HandKeypointDerivatives PosedHandKeypointDerivatives(const HandMeshModel& model,
                                                     const double* full_pose,
                                                     const double* betas,
                                                     const double* translation) {
  const HandMeshArrays& a = model.arrays();
  const int num_shape = model.num_shape();
  const Eigen::Map<const Eigen::VectorXd> beta(betas, num_shape);
  const PosedHandSkeleton<double> s =
      PoseHandSkeleton(model, full_pose, betas, translation);

  // Per joint: the rest position, its local rotation and left Jacobian, the angular
  // velocities u (column m: turning theta_jm), and the shape derivative of the posed
  // joint (rows 3 j .. 3 j + 2).
  std::array<Eigen::Vector3d, kMeshJoints> rest;
  std::array<Eigen::Matrix3d, kMeshJoints> local, left, u;
  Eigen::Matrix<double, 3 * kMeshJoints, Eigen::Dynamic> joint_d_shape(3 * kMeshJoints,
                                                                       num_shape);
  const RowMatrixXd& rest_d_shape = model.joint_shape_dirs();  // 48 x S
  for (int j = 0; j < kMeshJoints; ++j) {
    rest[j] = model.joint_template().col(j) + rest_d_shape.middleRows<3>(3 * j) * beta;
    const Eigen::Vector3d theta(full_pose[3 * j], full_pose[3 * j + 1],
                                full_pose[3 * j + 2]);
    local[j] = RotationFromAngleAxis(theta);
    left[j] = LeftJacobian(theta);
    const int parent = a.parents[j];
    if (parent < 0) {
      u[j] = left[j];
      joint_d_shape.middleRows<3>(3 * j) = rest_d_shape.middleRows<3>(3 * j);
    } else {
      u[j] = s.rotations[parent] * left[j];
      joint_d_shape.middleRows<3>(3 * j) =
          s.rotations[parent] * (rest_d_shape.middleRows<3>(3 * j) -
                                 rest_d_shape.middleRows<3>(3 * parent)) +
          joint_d_shape.middleRows<3>(3 * parent);
    }
  }

  HandKeypointDerivatives d;
  d.d_full_pose.setZero();
  d.d_shape.resize(kKeypointCoordinates, num_shape);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const int m = kMano21OfKeypoint[k];
    const int row = 3 * k;
    if (m < kMeshJoints) {
      d.keypoints[k] = s.joints[m];
      for (int above = a.parents[m]; above >= 0; above = a.parents[above]) {
        const Eigen::Vector3d lever = s.joints[m] - s.joints[above];
        for (int c = 0; c < 3; ++c) {
          d.d_full_pose.block<3, 1>(row, 3 * above + c) = u[above].col(c).cross(lever);
        }
      }
      d.d_shape.middleRows<3>(row) = joint_d_shape.middleRows<3>(3 * m);
      continue;
    }
    const int v = a.tip_vertices[m - kMeshJoints];
    d.keypoints[k] = PosedHandVertex(model, s, betas, v);
    const Eigen::Vector3d posed_rest =
        a.template_vertices.col(v) + a.shape_dirs.middleRows<3>(3 * v) * beta +
        a.pose_dirs.middleRows<3>(3 * v).cast<double>() * s.pose_feature;
    // Subtree sums of the weights (W) and the weighted transformed points (M).
    std::array<double, kMeshJoints> weight{};
    std::array<Eigen::Vector3d, kMeshJoints> moment;
    for (auto& x : moment) x.setZero();
    Eigen::Matrix3d blended = Eigen::Matrix3d::Zero();  // B
    Eigen::Matrix<double, 3, Eigen::Dynamic> shape_term =
        Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_shape);
    for (int i = model.weight_begin(v); i < model.weight_begin(v + 1); ++i) {
      const double w = model.weight_values()[i];
      const int j = model.weight_joints()[i];
      weight[j] += w;
      moment[j] += w * (s.rotations[j] * (posed_rest - rest[j]) + s.joints[j]);
      blended += w * s.rotations[j];
      shape_term += w * (joint_d_shape.middleRows<3>(3 * j) -
                         s.rotations[j] * rest_d_shape.middleRows<3>(3 * j));
    }
    for (int j = kMeshJoints - 1; j > 0; --j) {
      weight[a.parents[j]] += weight[j];
      moment[a.parents[j]] += moment[j];
    }
    for (int j = 0; j < kMeshJoints; ++j) {
      const Eigen::Vector3d lever = moment[j] - weight[j] * s.joints[j];
      // The pose blend shapes of joint j (no feature for the global rotation).
      const Eigen::Matrix<double, 3, 9> dirs =
          a.pose_dirs.block<3, 9>(3 * v, 9 * (j - 1 < 0 ? 0 : j - 1)).cast<double>();
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d column = u[j].col(c).cross(lever);
        if (j > 0) {
          const Matrix3dRow d_rotation = Skew(left[j].col(c)) * local[j];
          column += blended * (dirs * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(
                                          d_rotation.data()));
        }
        d.d_full_pose.block<3, 1>(row, 3 * j + c) = column;
      }
    }
    d.d_shape.middleRows<3>(row) = blended * a.shape_dirs.middleRows<3>(3 * v) + shape_term;
  }
  return d;
}

}  // namespace hoikit
