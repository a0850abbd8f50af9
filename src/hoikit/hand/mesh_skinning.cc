#include "hoikit/hand/mesh_skinning.h"

#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

void HandPoseSpace::Check(const HandMeshModel& model) const {
  const int available = model.arrays().num_pca_components();
  if (pca_components < 0 || pca_components > available) {
    ThrowUsage("pca_components = " + std::to_string(pca_components) +
               ": the model has 0 (axis-angle) to " + std::to_string(available) +
               " PCA components");
  }
}

PosedHandMesh PoseHandMesh(const HandMeshModel& model, const HandPoseSpace& space,
                           const HandMeshParameters& parameters) {
  space.Check(model);
  const Eigen::Index pose_size = space.hand_pose_size();
  if (parameters.hand_pose.size() != 0 && parameters.hand_pose.size() != pose_size) {
    ThrowUsage("hand pose has " + std::to_string(parameters.hand_pose.size()) +
               " values, expected " + std::to_string(pose_size));
  }
  if (parameters.shape.size() != 0 && parameters.shape.size() != model.num_shape()) {
    ThrowUsage("shape has " + std::to_string(parameters.shape.size()) +
               " values, the model has " + std::to_string(model.num_shape()));
  }
  const Eigen::VectorXd hand_pose = parameters.hand_pose.size() != 0
                                        ? parameters.hand_pose
                                        : Eigen::VectorXd::Zero(pose_size);
  const Eigen::VectorXd shape = parameters.shape.size() != 0
                                    ? parameters.shape
                                    : Eigen::VectorXd::Zero(model.num_shape());
  const Eigen::Matrix<double, kMeshFullPoseDims, 1> full_pose =
      FullHandPose(model, space, parameters.global_rotation.data(), hand_pose.data());
  const PosedHandSkeleton<double> skeleton = PoseHandSkeleton(
      model, full_pose.data(), shape.data(), parameters.translation.data());
  PosedHandMesh mesh;
  mesh.vertices = PosedHandVertices(model, skeleton, shape.data());
  mesh.joints = skeleton.joints;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const int m = kMano21OfKeypoint[k];
    mesh.keypoints[k] = m < kMeshJoints
                            ? skeleton.joints[m]
                            : Eigen::Vector3d(mesh.vertices.col(
                                  model.arrays().tip_vertices[m - kMeshJoints]));
  }
  return mesh;
}

}  // namespace hoikit
