#include "hoikit/hand/mesh_skinning.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "hoikit/core/error.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/matchers.h"

namespace hoikit {
namespace {

HandPoseSpace Flat() {
  HandPoseSpace space;
  space.flat_hand_mean = true;
  return space;
}

double MaxDifference(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(MeshSkinning, ZeroPoseAndShapeGiveTheTemplate) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  const PosedHandMesh rest = PoseHandMesh(model, Flat(), {});
  EXPECT_LT(MaxDifference(rest.vertices, model.arrays().template_vertices), 1e-15);
  for (int j = 0; j < kMeshJoints; ++j) {
    EXPECT_THAT(rest.joints[j], testing::EigenNear(model.joint_template().col(j), 1e-15));
  }
}

// The global rotation turns the hand about the wrist joint, then it is translated.
TEST(MeshSkinning, GlobalRotationTurnsAboutTheWristJoint) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  HandMeshParameters p;
  p.global_rotation = Eigen::Vector3d(0.4, -1.1, 2.0);
  p.translation = Eigen::Vector3d(0.2, -0.1, 0.5);
  const PosedHandMesh posed = PoseHandMesh(model, Flat(), p);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(p.global_rotation.norm(), p.global_rotation.normalized())
          .matrix();
  const Eigen::Vector3d wrist = model.joint_template().col(0);
  const Eigen::Matrix3Xd expected =
      (r * (model.arrays().template_vertices.colwise() - wrist)).colwise() +
      (wrist + p.translation);
  EXPECT_LT(MaxDifference(posed.vertices, expected), 1e-14);
  EXPECT_THAT(posed.joints[0],
              testing::EigenNear(Eigen::Vector3d(wrist + p.translation), 1e-15));
}

// One joint bent, no pose blend shapes: a vertex moves by its weight on that joint
// times the rigid motion about the joint.
TEST(MeshSkinning, OneJointBendsItsVerticesByTheirWeight) {
  HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  arrays.pose_dirs.setZero();
  const HandMeshModel model(arrays);
  const int dip = 3;  // index3
  const Eigen::Vector3d axis_angle(0.9, 0.2, -0.3);
  HandMeshParameters p;
  p.hand_pose = Eigen::VectorXd::Zero(45);
  p.hand_pose.segment<3>(3 * (dip - 1)) = axis_angle;
  const PosedHandMesh posed = PoseHandMesh(model, Flat(), p);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).matrix();
  const Eigen::Vector3d joint = model.joint_template().col(dip);
  int moved = 0;
  for (int v = 0; v < model.num_vertices(); ++v) {
    const Eigen::Vector3d x = arrays.template_vertices.col(v);
    const double w = arrays.skinning_weights(dip, v);
    const Eigen::Vector3d expected =
        x + w * (r - Eigen::Matrix3d::Identity()) * (x - joint);
    ASSERT_THAT(Eigen::Vector3d(posed.vertices.col(v)),
                testing::EigenNear(expected, 1e-15))
        << "vertex " << v;
    moved += w > 0.0;
  }
  EXPECT_GT(moved, 10);
}

// posedirs' column 9 (j - 1) + 3 a + b multiplies entry (a, b) of R_j - I.
TEST(MeshSkinning, PoseFeatureIsRMinusIdentityRowMajor) {
  HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  arrays.pose_dirs.setZero();
  arrays.skinning_weights.setZero();
  arrays.skinning_weights.row(0).setOnes();  // every vertex on the wrist: no skinning
  const int vertex = 7, coordinate = 1, joint = 4, a = 0, b = 2;
  arrays.pose_dirs(3 * vertex + coordinate, 9 * (joint - 1) + 3 * a + b) = 1.0;
  const HandMeshModel model(arrays);
  HandMeshParameters p;
  p.hand_pose = Eigen::VectorXd::Zero(45);
  const Eigen::Vector3d axis_angle(0.3, -0.5, 0.7);
  p.hand_pose.segment<3>(3 * (joint - 1)) = axis_angle;
  const PosedHandMesh posed = PoseHandMesh(model, Flat(), p);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).matrix();
  Eigen::Matrix3Xd expected = arrays.template_vertices;
  expected(coordinate, vertex) += r(a, b);
  // The AVX-512 kernel sums the pose features in float32 (its bound, mesh_block_sums.cc:
  // 11 2^-24 |feature| here, < 1e-6 m); a wrong column would move the vertex by |r(a, b)|
  // or move another one.
  EXPECT_LT(MaxDifference(posed.vertices, expected), 1e-6);
}

TEST(MeshSkinning, PcaAndMeanComposeTheFullPose) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  const Eigen::Vector3d global(0.1, 0.2, 0.3);
  const Eigen::VectorXd coefficients = Eigen::VectorXd::Random(6);
  HandPoseSpace space;
  space.pca_components = 6;
  const auto full = FullHandPose(model, space, global.data(), coefficients.data());
  const Eigen::VectorXd hand =
      model.arrays().pca_components.topRows(6).transpose() * coefficients +
      model.arrays().pca_mean;
  EXPECT_THAT(Eigen::Vector3d(full.head<3>()), testing::EigenNear(global, 1e-15));
  EXPECT_LT((full.tail<45>() - hand).cwiseAbs().maxCoeff(), 1e-15);
  space.flat_hand_mean = true;
  const auto flat = FullHandPose(model, space, global.data(), coefficients.data());
  EXPECT_LT((flat.tail<45>() - (hand - model.arrays().pca_mean)).cwiseAbs().maxCoeff(),
            1e-15);
}

TEST(MeshSkinning, KeypointsAreJointsAndTipVerticesInHoikitsOrder) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  HandMeshParameters p;
  p.hand_pose = 0.3 * Eigen::VectorXd::Random(45);
  const PosedHandMesh posed = PoseHandMesh(model, HandPoseSpace{}, p);
  EXPECT_EQ(posed.keypoints[kThumbCmc], posed.joints[13]);
  EXPECT_EQ(posed.keypoints[kPinkyMcp], posed.joints[7]);
  EXPECT_EQ(posed.keypoints[kRingDip], posed.joints[12]);
  EXPECT_EQ(posed.keypoints[kThumbTip],
            Eigen::Vector3d(posed.vertices.col(model.arrays().tip_vertices[0])));
  EXPECT_EQ(posed.keypoints[kPinkyTip],
            Eigen::Vector3d(posed.vertices.col(model.arrays().tip_vertices[4])));
  for (int m = 0; m < kMeshKeypoints; ++m) {
    EXPECT_EQ(kMano21OfKeypoint[kKeypointOfMano21[m]], m);
  }
}

TEST(MeshSkinning, RejectsSpacesAndParametersThatDoNotFit) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  HandPoseSpace space;
  space.pca_components = 46;
  EXPECT_NE(testing::ErrorMessage([&] { space.Check(model); }, ErrorKind::kUsage)
                .find("pca_components = 46"),
            std::string::npos);
  HandMeshParameters p;
  p.shape = Eigen::VectorXd::Zero(3);
  EXPECT_NE(testing::ErrorMessage([&] { PoseHandMesh(model, HandPoseSpace{}, p); },
                                  ErrorKind::kUsage)
                .find("shape has 3 values, the model has 10"),
            std::string::npos);
}

// Ceres Jets through the whole pass: the values are the double pass's, the derivatives
// central differences'.
constexpr int kSkinningParameters = 3 + 45 + 10 + 3;
using SkinningJet = ceres::Jet<double, kSkinningParameters>;

template <typename T>
std::array<Vector3T<T>, kNumHandKeypoints + 2> Evaluate(const HandMeshModel& model,
                                                        const T* x, int vertex) {
  HandPoseSpace space;
  const auto full = FullHandPose(model, space, x, x + 3);
  const PosedHandSkeleton<T> skeleton =
      PoseHandSkeleton(model, full.data(), x + 48, x + 58);
  std::array<Vector3T<T>, kNumHandKeypoints + 2> out;
  const auto keypoints = PosedHandKeypoints(model, skeleton, x + 48);
  for (int k = 0; k < kNumHandKeypoints; ++k) out[k] = keypoints[k];
  out[kNumHandKeypoints] = PosedHandVertex(model, skeleton, x + 48, vertex);
  out[kNumHandKeypoints + 1] = PosedHandVertices(model, skeleton, x + 48).col(vertex);
  return out;
}

TEST(MeshSkinning, JetsMatchDoublesAndCentralDifferences) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  Eigen::Matrix<double, kSkinningParameters, 1> x =
      0.4 * Eigen::Matrix<double, kSkinningParameters, 1>::Random();
  x.tail<3>() << 0.05, -0.02, 0.3;
  const int vertex = 250;
  std::array<SkinningJet, kSkinningParameters> jets;
  for (int i = 0; i < kSkinningParameters; ++i) jets[i] = SkinningJet(x(i), i);
  const auto with_jets = Evaluate(model, jets.data(), vertex);
  const auto with_doubles = Evaluate(model, x.data(), vertex);
  const double h = 1e-6;
  for (int i = 0; i < kSkinningParameters; ++i) {
    Eigen::Matrix<double, kSkinningParameters, 1> plus = x, minus = x;
    plus(i) += h;
    minus(i) -= h;
    const auto up = Evaluate(model, plus.data(), vertex);
    const auto down = Evaluate(model, minus.data(), vertex);
    for (int p = 0; p < kNumHandKeypoints + 2; ++p) {
      for (int k = 0; k < 3; ++k) {
        if (i == 0) {
          ASSERT_NEAR(with_jets[p](k).a, with_doubles[p](k), 1e-15) << "point " << p;
        }
        const double numeric = (up[p](k) - down[p](k)) / (2.0 * h);
        ASSERT_NEAR(with_jets[p](k).v(i), numeric, 1e-8)
            << "point " << p << " coordinate " << k << " parameter " << i;
      }
    }
  }
}

}  // namespace
}  // namespace hoikit
