// The forward pass of a HandMeshModel (mesh_model.h): MANO's linear blend skinning as
// MANO's reference code (webuser/lbs.py, verts.py) and smplx (smplx/lbs.py) compute it,
// templated on the scalar type so that ceres::Jet passes through (the Ceres cost
// functors of a fit call these with T = Jet; everything else with T = double):
//
//   1. shape blend      v_shaped = v_template + shapedirs beta
//   2. rest joints      J = J_regressor v_shaped        (mesh_model.h: precomputed)
//   3. pose feature     f = [R(theta_j) - I for j = 1..15], each 3x3 row-major (135)
//   4. pose blend       v_posed = v_shaped + posedirs f
//   5. rigid transforms G_0 = [R_0 | J_0], G_j = G_parent(j) [R_j | J_j - J_parent(j)]
//   6. skinning         v = sum_j w_vj (G_j v_posed - G_j J_j)   ("G'_j" of smplx)
//   7. translation      + transl (smplx's transl, metres; joints too)
//
// theta_j are the 16 axis-angles of the full pose (radians, each relative to its
// parent, in the rest frame's axes; MANO joint order, mano_layout.h); R(.) is
// Rodrigues' formula, exact (MANO uses cv2.Rodrigues; smplx's batch_rodrigues adds
// 1e-8 to the vector before taking its norm, so smplx itself differs from the exact
// formula by ~1e-8 m). A fit's parameter blocks map onto the pointer arguments: the
// global rotation (3), the hand pose (45 axis-angles or C PCA coefficients), the shape
// (S betas) and the translation (3).
//
// Cost (bench/hand_mesh_bench.cc, one core, MANO's sizes, median CPU time on a loaded
// machine; docs/hand_model.md "Speed"): skeleton ~1 us, the 21 keypoints ~2 us (351 us
// with Jets of all 61 parameters), the full 778-vertex mesh 28-38 us (1.05-1.15x the
// time to stream its 1.26 MB of float32 posedirs once), 14 us per hand batched by four;
// a fit should evaluate only the vertices it needs (PosedHandVertex). The keypoints
// with their derivatives in closed form: keypoint_jacobian.h (11-16 us).
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <type_traits>
#include <vector>

#include "hoikit/geometry/rotation_autodiff.h"
#include "hoikit/hand/mesh_model.h"

namespace hoikit {

// How the hand pose values map to MANO's 15 joint rotations (smplx's MANO layer
// options use_pca / num_pca_comps / flat_hand_mean).
struct HandPoseSpace {
  // 0: the hand pose is 45 axis-angle values (joints 1..15, radians). 1..C: it is that
  // many PCA coefficients, hand pose = coefficients hands_components[:n] (MANO's and
  // smplx's use_pca; smplx's default is 6, manotorch's 15).
  int pca_components = 0;
  // MANO's flat_hand_mean. false: the hand pose is added to hands_mean, the model's
  // mean pose, a relaxed curled hand (MANO's load_model and smplx's default); true: it
  // is used as is, so zeros give the flat template hand (manotorch's and manopth's
  // default).
  bool flat_hand_mean = false;

  int hand_pose_size() const {
    return pca_components == 0 ? kMeshHandPoseDims : pca_components;
  }
  // Throws hoikit::Error (kUsage) when pca_components is negative or more than the
  // model has.
  void Check(const HandMeshModel& model) const;
};

template <typename T>
using Vector3T = Eigen::Matrix<T, 3, 1>;

// The posed skeleton: what skinning a vertex needs besides the vertex's own rows.
template <typename T>
struct PosedHandSkeleton {
  // Rotation of G_j: the model frame from joint j's frame (rest-aligned).
  std::array<Eigen::Matrix<T, 3, 3>, kMeshJoints> rotations;
  // Posed joint positions, model frame, translation included, metres.
  std::array<Vector3T<T>, kMeshJoints> joints;
  // G'_j plus the translation: a rest point x of joint j goes to rotations[j] x +
  // offsets[j].
  std::array<Vector3T<T>, kMeshJoints> offsets;
  Eigen::Matrix<T, kMeshPoseFeatures, 1> pose_feature;  // step 3
};

// Rows first_row .. first_row + R - 1 of a row-major double or float matrix times the
// vector x (as many values as the matrix has columns), for any T, in double precision
// (a float converts to a double exactly): Eigen's large product kernels need one
// scalar type, and copying the blend shapes into Jets would cost megabytes.
template <int R, typename T, typename Matrix>
Eigen::Matrix<T, R, 1> RowsTimesVector(const Matrix& m, Eigen::Index first_row,
                                       const T* x) {
  static_assert(Matrix::IsRowMajor);
  Eigen::Matrix<T, R, 1> result = Eigen::Matrix<T, R, 1>::Zero();
  for (int r = 0; r < R; ++r) {
    const auto* row = m.data() + (first_row + r) * m.cols();
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      result(r) += static_cast<double>(row[c]) * x[c];
    }
  }
  return result;
}

// MANO's full pose (48 values: global rotation, then joints 1..15) from the global
// rotation (3, angle-axis, radians) and space.hand_pose_size() hand pose values, with
// hands_mean added unless flat_hand_mean (smplx MANO.forward: full_pose += pose_mean).
template <typename T>
Eigen::Matrix<T, kMeshFullPoseDims, 1> FullHandPose(const HandMeshModel& model,
                                                    const HandPoseSpace& space,
                                                    const T* global_rotation,
                                                    const T* hand_pose) {
  const HandMeshArrays& a = model.arrays();
  Eigen::Matrix<T, kMeshFullPoseDims, 1> full;
  for (int i = 0; i < 3; ++i) full(i) = global_rotation[i];
  for (int i = 0; i < kMeshHandPoseDims; ++i) {
    full(3 + i) = space.flat_hand_mean ? T(0.0) : T(a.pca_mean(i));
  }
  if (space.pca_components == 0) {
    for (int i = 0; i < kMeshHandPoseDims; ++i) full(3 + i) += hand_pose[i];
  } else {
    for (int c = 0; c < space.pca_components; ++c) {
      for (int i = 0; i < kMeshHandPoseDims; ++i) {
        full(3 + i) += hand_pose[c] * a.pca_components(c, i);
      }
    }
  }
  return full;
}

// Steps 2, 3, 5 and 7: the rest joints of `betas` (num_shape values), the joint
// rotations of `full_pose` (48 values), the rigid transforms along the tree, and the
// translation (3 values, metres).
template <typename T>
PosedHandSkeleton<T> PoseHandSkeleton(const HandMeshModel& model, const T* full_pose,
                                      const T* betas, const T* translation) {
  const Eigen::Map<const Vector3T<T>> t(translation);
  std::array<Vector3T<T>, kMeshJoints> rest;
  PosedHandSkeleton<T> s;
  for (int j = 0; j < kMeshJoints; ++j) {
    rest[j] = model.joint_template().col(j).template cast<T>() +
              RowsTimesVector<3>(model.joint_shape_dirs(), 3 * j, betas);
    const Eigen::Matrix<T, 3, 3> local = RotationFromAngleAxis(
        Vector3T<T>(Eigen::Map<const Vector3T<T>>(full_pose + 3 * j)));
    if (j > 0) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          s.pose_feature(9 * (j - 1) + 3 * r + c) = local(r, c) - T(r == c ? 1.0 : 0.0);
        }
      }
    }
    const int parent = model.arrays().parents[j];  // < j: MANO's tree (checked)
    Vector3T<T> position;
    if (parent < 0) {
      s.rotations[j] = local;
      position = rest[j];
    } else {
      s.rotations[j] = s.rotations[parent] * local;
      position = s.rotations[parent] * (rest[j] - rest[parent]) + (s.joints[parent] - t);
    }
    s.joints[j] = position + t;
    s.offsets[j] = position - s.rotations[j] * rest[j] + t;
  }
  return s;
}

// Steps 1, 4 and 6 for one vertex: its posed position, model frame, metres.
template <typename T>
Vector3T<T> PosedHandVertex(const HandMeshModel& model,
                            const PosedHandSkeleton<T>& skeleton, const T* betas,
                            int vertex) {
  const HandMeshArrays& a = model.arrays();
  const Vector3T<T> rest =
      a.template_vertices.col(vertex).template cast<T>() +
      RowsTimesVector<3>(a.shape_dirs, 3 * vertex, betas) +
      RowsTimesVector<3>(a.pose_dirs, 3 * vertex, skeleton.pose_feature.data());
  Eigen::Matrix<T, 3, 3> rotation = Eigen::Matrix<T, 3, 3>::Zero();
  Vector3T<T> offset = Vector3T<T>::Zero();
  for (int i = model.weight_begin(vertex); i < model.weight_begin(vertex + 1); ++i) {
    const double w = model.weight_values()[i];
    const int j = model.weight_joints()[i];
    rotation += w * skeleton.rotations[j];
    offset += w * skeleton.offsets[j];
  }
  return rotation * rest + offset;
}

// Steps 1, 4 and 6 for every vertex with doubles (mesh_vertices.cc): one sweep over
// the model's blocks (mesh_blocks.h), skipping pose features that are exactly zero,
// skinning from the nonzero weights (or, dense weights, from one 12 x 16 by 16 x V
// product).
Eigen::Matrix3Xd PosedHandVerticesOfDoubles(const HandMeshModel& model,
                                            const PosedHandSkeleton<double>& skeleton,
                                            const double* betas);

// Steps 1, 4 and 6 for every vertex (3 x V, model frame, metres). With Jets:
// PosedHandVertex for each vertex.
template <typename T>
Eigen::Matrix<T, 3, Eigen::Dynamic> PosedHandVertices(
    const HandMeshModel& model, const PosedHandSkeleton<T>& skeleton, const T* betas) {
  if constexpr (std::is_same_v<T, double>) {
    return PosedHandVerticesOfDoubles(model, skeleton, betas);
  } else {
    const int num_vertices = model.num_vertices();
    Eigen::Matrix<T, 3, Eigen::Dynamic> vertices(3, num_vertices);
    for (int v = 0; v < num_vertices; ++v) {
      vertices.col(v) = PosedHandVertex(model, skeleton, betas, v);
    }
    return vertices;
  }
}

// Several hands (or frames) of one model at once: the vertices of hand h from
// skeletons[h] and column h of betas (num_shape x hands). Groups of four hands share
// one sweep over the blend shapes, so the arithmetic per byte read is four times that
// of PosedHandVertices (a matrix-matrix instead of a matrix-vector product); the
// results equal PosedHandVertices' to rounding (~1e-16 m). Throws hoikit::Error
// (kUsage) when betas' size does not match.
std::vector<Eigen::Matrix3Xd> PosedHandVerticesBatch(
    const HandMeshModel& model, std::span<const PosedHandSkeleton<double>> skeletons,
    const Eigen::MatrixXd& betas);

// The 21 keypoints in hoikit's order (skeleton.h): the 16 posed joints and the 5
// tip_vertices, through kMano21OfKeypoint.
template <typename T>
std::array<Vector3T<T>, kNumHandKeypoints> PosedHandKeypoints(
    const HandMeshModel& model, const PosedHandSkeleton<T>& skeleton, const T* betas) {
  std::array<Vector3T<T>, kNumHandKeypoints> keypoints;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const int m = kMano21OfKeypoint[k];
    keypoints[k] = m < kMeshJoints
                       ? skeleton.joints[m]
                       : PosedHandVertex(model, skeleton, betas,
                                         model.arrays().tip_vertices[m - kMeshJoints]);
  }
  return keypoints;
}

// The forward pass with doubles, for everything but a fit.
struct HandMeshParameters {
  Eigen::Vector3d global_rotation = Eigen::Vector3d::Zero();  // angle-axis, radians
  Eigen::VectorXd hand_pose;  // HandPoseSpace::hand_pose_size() values; empty = zeros
  Eigen::VectorXd shape;      // betas, num_shape() values; empty = zeros
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // metres
};

struct PosedHandMesh {
  Eigen::Matrix3Xd vertices;                                 // 3 x V, model frame, metres
  std::array<Eigen::Vector3d, kMeshJoints> joints;           // MANO's order
  std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints;  // hoikit's order
};

// Throws hoikit::Error (kUsage) when the space does not fit the model or the hand pose
// or shape has the wrong number of values.
PosedHandMesh PoseHandMesh(const HandMeshModel& model, const HandPoseSpace& space,
                           const HandMeshParameters& parameters);

}  // namespace hoikit
