// The 21 keypoints of a HandMeshModel (the forward pass of mesh_skinning.h, doubles)
// with their exact first derivatives with respect to the full pose, the shape and the
// translation, in closed form: what a fit's keypoint terms need, without Ceres Jets.
//
// With A_j the rotation of G_j, P_j the posed joint j and Jl(theta) the left Jacobian
// of Rodrigues' formula (dR(theta)/dtheta_m = [Jl(theta) e_m]x R(theta)), turning the
// axis-angle of joint k by d theta_m turns everything below k about P_k with the
// angular velocity u_km = A_parent(k) Jl(theta_k) e_m, so
//   joint j below k:  dP_j / dtheta_km = u_km x (P_j - P_k)
//   vertex v:         dv / dtheta_km   = u_km x (M_k - W_k P_k)
//                                        + B posedirs_v d vec(R_k - I) / dtheta_km
// where W_k and M_k sum w_vj and w_vj Y_vj over k's subtree (Y_vj = joint j's transform
// of v's posed rest position) and B = sum_j w_vj A_j; the shape moves the rest joints
// (joint_shape_dirs) and the vertex (shapedirs); the translation adds the identity.
//
// Cost (bench/hand_mesh_bench.cc, BM_KeypointDerivatives, MANO's sizes, median CPU time
// on a shared machine): 17.5 us with dense weights, 11.3 us with four per vertex, for
// the derivatives by all 61 parameters, against 420 us for the same keypoints with
// ceres::Jet<double, 61> (BM_KeypointsJet). A test checks the values against
// PosedHandKeypoints and the derivatives against Jets (1e-12).
#pragma once

#include <Eigen/Core>
#include <array>

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

inline constexpr int kKeypointCoordinates = 3 * kNumHandKeypoints;  // 63

struct HandKeypointDerivatives {
  // hoikit's order (skeleton.h), model frame plus the translation, metres.
  std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints;
  // Row 3 k + i: coordinate i of keypoint k. Columns: the 48 full-pose values
  // (mesh_skinning.h's FullHandPose: global rotation, then joints 1..15), metres per
  // radian. The derivative by the translation is the identity for every keypoint.
  Eigen::Matrix<double, kKeypointCoordinates, kMeshFullPoseDims> d_full_pose;
  // Metres per unit beta, 63 x num_shape().
  Eigen::Matrix<double, kKeypointCoordinates, Eigen::Dynamic> d_shape;
};

// The keypoints of full_pose (48 values, radians), betas (num_shape() values) and the
// translation (3, metres), and their derivatives.
HandKeypointDerivatives PosedHandKeypointDerivatives(const HandMeshModel& model,
                                                     const double* full_pose,
                                                     const double* betas,
                                                     const double* translation);

}  // namespace hoikit
