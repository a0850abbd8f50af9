#include "hoikit/hand/mesh_model.h"

#include <string>
#include <utility>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr int kMaxShape = 300;  // SMPL-X's shape space; MANO has 10

std::string Dims(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

// An issue when `m` is not rows x cols; `layout` names the expected file shape.
std::optional<HandMeshArraysIssue> SizeIssue(const std::string& field, Eigen::Index rows,
                                             Eigen::Index cols, Eigen::Index want_rows,
                                             Eigen::Index want_cols,
                                             const std::string& layout) {
  if (rows == want_rows && cols == want_cols) return std::nullopt;
  return HandMeshArraysIssue{field, "is " + Dims(rows, cols) + " in memory, expected " +
                                        Dims(want_rows, want_cols) + " (" + layout + ")"};
}

template <typename Derived>
std::optional<HandMeshArraysIssue> FiniteIssue(const std::string& field,
                                               const Eigen::DenseBase<Derived>& m) {
  if (m.allFinite()) return std::nullopt;
  return HandMeshArraysIssue{field, "has a value that is not finite"};
}

std::optional<HandMeshArraysIssue> SizesIssue(const HandMeshArrays& a) {
  const Eigen::Index v = a.num_vertices();
  const Eigen::Index s = a.num_shape();
  const Eigen::Index c = a.num_pca_components();
  if (v < 1) return HandMeshArraysIssue{"v_template", "has no vertices"};
  if (a.num_faces() < 1) return HandMeshArraysIssue{"faces", "has no faces"};
  if (auto i =
          SizeIssue("J_regressor", a.joint_regressor.rows(), a.joint_regressor.cols(),
                    kMeshJoints, v, "16 joints x V vertices")) {
    return i;
  }
  if (auto i = SizeIssue("weights", a.skinning_weights.cols(), a.skinning_weights.rows(),
                         v, kMeshJoints, "V vertices x 16 joints")) {
    return i;
  }
  if (s < 1 || s > kMaxShape || a.shape_dirs.rows() != 3 * v) {
    return HandMeshArraysIssue{
        "shapedirs", "is " + Dims(a.shape_dirs.rows(), s) +
                         ", expected 3V = " + std::to_string(3 * v) + " rows and 1.." +
                         std::to_string(kMaxShape) + " shape directions"};
  }
  if (auto i = SizeIssue("posedirs", a.pose_dirs.rows(), a.pose_dirs.cols(), 3 * v,
                         kMeshPoseFeatures, "3V x 135 = 9 x 15 joints")) {
    return i;
  }
  if (c < 1 || c > kMeshHandPoseDims || a.pca_components.cols() != kMeshHandPoseDims) {
    return HandMeshArraysIssue{"hands_components",
                               "is " + Dims(c, a.pca_components.cols()) +
                                   ", expected 1..45 components of 45 values"};
  }
  if (a.pca_mean.size() != kMeshHandPoseDims) {
    return HandMeshArraysIssue{"hands_mean", "has " + std::to_string(a.pca_mean.size()) +
                                                 " values, expected 45"};
  }
  return std::nullopt;
}

std::optional<HandMeshArraysIssue> IndicesIssue(const HandMeshArrays& a) {
  const int v = a.num_vertices();
  for (int f = 0; f < a.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int id = a.faces(k, f);
      if (id < 0 || id >= v) {
        return HandMeshArraysIssue{
            "faces", "face " + std::to_string(f) + " names vertex " + std::to_string(id) +
                         ", outside [0, " + std::to_string(v) + ")"};
      }
    }
  }
  for (int t = 0; t < kMeshTips; ++t) {
    if (a.tip_vertices[t] < 0 || a.tip_vertices[t] >= v) {
      return HandMeshArraysIssue{
          "tip_vertices", "tip " + std::to_string(t) + " is vertex " +
                              std::to_string(a.tip_vertices[t]) + ", outside [0, " +
                              std::to_string(v) + ")"};
    }
  }
  for (int j = 0; j < kMeshJoints; ++j) {
    if (a.parents[j] != kManoParents[j]) {
      return HandMeshArraysIssue{
          "parents", "joint " + std::to_string(j) + " (" + std::string(ManoJointName(j)) +
                         ") has parent " + std::to_string(a.parents[j]) + ", MANO's is " +
                         std::to_string(kManoParents[j]) +
                         ": the kinematic tree must be MANO's"};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<HandMeshArraysIssue> FindHandMeshArraysIssue(const HandMeshArrays& a) {
  if (auto i = SizesIssue(a)) return i;
  if (auto i = IndicesIssue(a)) return i;
  if (auto i = FiniteIssue("v_template", a.template_vertices)) return i;
  if (auto i = FiniteIssue("J_regressor", a.joint_regressor)) return i;
  if (auto i = FiniteIssue("weights", a.skinning_weights)) return i;
  if (auto i = FiniteIssue("shapedirs", a.shape_dirs)) return i;
  if (auto i = FiniteIssue("posedirs", a.pose_dirs)) return i;
  if (auto i = FiniteIssue("hands_components", a.pca_components)) return i;
  if (auto i = FiniteIssue("hands_mean", a.pca_mean)) return i;
  return std::nullopt;
}

HandMeshModel::HandMeshModel(HandMeshArrays arrays) : arrays_(std::move(arrays)) {
  if (const auto issue = FindHandMeshArraysIssue(arrays_)) {
    ThrowBadInput("hand mesh model: " + issue->what, ErrorLocation({}, 0, issue->field));
  }
  joint_template_ = arrays_.template_vertices * arrays_.joint_regressor.transpose();
  const int v = num_vertices();
  const int s = num_shape();
  joint_shape_dirs_ = RowMatrixXd::Zero(3 * kMeshJoints, s);
  for (int k = 0; k < 3; ++k) {
    // Rows k, k + 3, ... of shapedirs: coordinate k of every vertex (V x S).
    const auto coordinate_rows = Eigen::Map<const RowMatrixXd, 0, Eigen::OuterStride<>>(
        arrays_.shape_dirs.data() + k * s, v, s, Eigen::OuterStride<>(3 * s));
    const RowMatrixXd joint_rows = arrays_.joint_regressor * coordinate_rows;  // 16 x S
    for (int j = 0; j < kMeshJoints; ++j) {
      joint_shape_dirs_.row(3 * j + k) = joint_rows.row(j);
    }
  }
  weight_begin_.reserve(v + 1);
  for (int vertex = 0; vertex < v; ++vertex) {
    weight_begin_.push_back(static_cast<int>(weight_values_.size()));
    for (int j = 0; j < kMeshJoints; ++j) {
      const double w = arrays_.skinning_weights(j, vertex);
      if (w == 0.0) continue;
      weight_joints_.push_back(j);
      weight_values_.push_back(w);
    }
  }
  weight_begin_.push_back(static_cast<int>(weight_values_.size()));
  blocks_ = BlockHandMeshArrays(arrays_);
}

}  // namespace hoikit
