#include "hoikit/hand/standin_hand.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/hand/hand_model.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/metrics/mesh_inside.h"
#include "hoikit/testing/matchers.h"

namespace hoikit {
namespace {

TriangleMesh MeshOf(const Eigen::Matrix3Xd& vertices, const HandMeshArrays& arrays) {
  return {vertices, arrays.faces};
}

double SignedVolume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

class StandInHandTest : public ::testing::TestWithParam<HandSide> {};

TEST_P(StandInHandTest, HasMANOsStructureAndValidArrays) {
  const HandMeshArrays a = StandInHandArrays(GetParam());
  EXPECT_FALSE(FindHandMeshArraysIssue(a).has_value());
  EXPECT_EQ(a.num_vertices(), 413);
  EXPECT_EQ(a.num_faces(), 822);  // closed genus-0 surface: F = 2V - 4
  EXPECT_EQ(a.num_shape(), 10);
  EXPECT_EQ(a.num_pca_components(), 45);
  EXPECT_EQ(a.origin, HandMeshOrigin::kStandIn);
  EXPECT_EQ(a.side, GetParam());
  EXPECT_NE(a.description.find("NOT MANO"), std::string::npos);
  for (int j = 0; j < kMeshJoints; ++j) {
    EXPECT_NEAR(a.joint_regressor.row(j).sum(), 1.0, 1e-12) << "joint " << j;
  }
  EXPECT_GE(a.joint_regressor.minCoeff(), 0.0);
  for (int v = 0; v < a.num_vertices(); ++v) {
    ASSERT_NEAR(a.skinning_weights.col(v).sum(), 1.0, 1e-12) << "vertex " << v;
  }
  EXPECT_GE(a.skinning_weights.minCoeff(), 0.0);
  const RowMatrixXd gram = a.pca_components * a.pca_components.transpose();
  EXPECT_LT((gram - RowMatrixXd::Identity(45, 45)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_P(StandInHandTest, IsClosedOutwardAndHandSized) {
  const HandMeshArrays a = StandInHandArrays(GetParam());
  const TriangleMesh mesh = MeshOf(a.template_vertices, a);
  EXPECT_TRUE(IsClosed(mesh));
  // An adult hand displaces about 350-450 ml; the stand-in adds a wrist stump.
  const double volume_ml = SignedVolume(mesh) * 1e6;
  EXPECT_GT(volume_ml, 250.0);
  EXPECT_LT(volume_ml, 600.0);
  const Eigen::Vector3d extent =
      a.template_vertices.rowwise().maxCoeff() - a.template_vertices.rowwise().minCoeff();
  EXPECT_GT(extent.y(), 0.18);  // wrist stump to middle fingertip
  EXPECT_LT(extent.y(), 0.23);
}

TEST_P(StandInHandTest, RestJointsAreTheAverageHandAndInsideTheMesh) {
  const HandSide side = GetParam();
  const HandMeshModel model(StandInHandArrays(side));
  HandPoseSpace flat;
  flat.flat_hand_mean = true;
  const PosedHandMesh rest = PoseHandMesh(model, flat, {});
  const auto truth =
      HandKeypointsInHand(AverageHandShape(), HandArticulation{}, HandSide::kRight);
  const TriangleMesh mesh = MeshOf(rest.vertices, model.arrays());
  const InsideTester inside(mesh);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    Eigen::Vector3d expected = truth[k] - truth[kWrist];
    if (side == HandSide::kLeft) expected.x() = -expected.x();
    EXPECT_THAT(rest.keypoints[k], testing::EigenNear(expected, 1e-12))
        << HandKeypointName(k);
    if (kMano21OfKeypoint[k] < kMeshJoints) {  // a joint, not a tip (on the surface)
      EXPECT_TRUE(inside.Contains(rest.keypoints[k])) << HandKeypointName(k);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sides, StandInHandTest,
                         ::testing::Values(HandSide::kRight, HandSide::kLeft));

// The left model is the right one mirrored: the mirrored pose of the mirrored hand.
TEST(StandInHand, LeftIsTheMirrorImageOfTheRight) {
  const HandMeshModel right(StandInHandArrays(HandSide::kRight));
  const HandMeshModel left(StandInHandArrays(HandSide::kLeft));
  const Eigen::Vector3d axis_mirror(1.0, -1.0, -1.0);
  for (const int pca : {0, 12}) {
    for (const bool flat : {false, true}) {
      HandPoseSpace space;
      space.pca_components = pca;
      space.flat_hand_mean = flat;
      HandMeshParameters p;
      p.global_rotation = Eigen::Vector3d(0.3, -0.7, 0.2);
      p.hand_pose = 0.4 * Eigen::VectorXd::Random(space.hand_pose_size());
      p.shape = Eigen::VectorXd::Random(10);
      p.translation = Eigen::Vector3d(0.1, -0.05, 0.4);
      HandMeshParameters q = p;
      q.global_rotation = p.global_rotation.cwiseProduct(axis_mirror);
      if (pca == 0) {
        for (int j = 0; j < 15; ++j) {
          q.hand_pose.segment<3>(3 * j) =
              p.hand_pose.segment<3>(3 * j).cwiseProduct(axis_mirror);
        }
      }
      q.translation.x() = -p.translation.x();
      const PosedHandMesh r = PoseHandMesh(right, space, p);
      const PosedHandMesh l = PoseHandMesh(left, space, q);
      Eigen::Matrix3Xd mirrored = r.vertices;
      mirrored.row(0) *= -1.0;
      EXPECT_LT((mirrored - l.vertices).cwiseAbs().maxCoeff(), 1e-12)
          << "pca " << pca << " flat " << flat;
    }
  }
}

TEST(StandInHand, ShapeDirectionsDoWhatTheySay) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  HandPoseSpace flat;
  flat.flat_hand_mean = true;
  HandMeshParameters size;
  size.shape = Eigen::VectorXd::Unit(10, 0);
  const PosedHandMesh bigger = PoseHandMesh(model, flat, size);
  EXPECT_LT(
      (bigger.vertices - 1.06 * model.arrays().template_vertices).cwiseAbs().maxCoeff(),
      1e-12);
  HandMeshParameters fingers;
  fingers.shape = -2.0 * Eigen::VectorXd::Unit(10, 3);  // 10 % shorter fingers
  const PosedHandMesh shorter = PoseHandMesh(model, flat, fingers);
  const PosedHandMesh rest = PoseHandMesh(model, flat, {});
  const Eigen::Vector3d mcp_to_tip =
      rest.keypoints[kMiddleTip] - rest.keypoints[kMiddleMcp];
  EXPECT_THAT(
      Eigen::Vector3d(shorter.keypoints[kMiddleTip] - shorter.keypoints[kMiddleMcp]),
      testing::EigenNear(Eigen::Vector3d(0.9 * mcp_to_tip), 1e-12));
}

// Bending a joint by theta pushes its ring out by 2 c (1 - cos theta) (before
// skinning): the pose blend shapes on R - I's diagonal.
TEST(StandInHand, JointRingsBulgeAsTheJointBends) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  const HandMeshArrays& a = model.arrays();
  const double theta = 1.2;
  const Eigen::Matrix3d bend =
      Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).matrix();
  Eigen::Matrix<double, kMeshPoseFeatures, 1> feature =
      Eigen::Matrix<double, kMeshPoseFeatures, 1>::Zero();
  const int pip = 5;  // middle2
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      feature(9 * (pip - 1) + 3 * r + c) = bend(r, c) - (r == c);
  }
  int bulging = 0;
  for (int v = 0; v < a.num_vertices(); ++v) {
    const Eigen::Vector3d offset =
        a.pose_dirs.middleRows<3>(3 * v).cast<double>() * feature;
    if (offset.norm() == 0.0) continue;
    ++bulging;
    // posedirs are rounded to half precision (pose_dirs_half.h): each value within
    // 2^-12 of its group's binade, so within a relative 2^-11 of the bulge.
    const double bulge = 2.0 * kStandInBulge * (1.0 - std::cos(theta));
    EXPECT_NEAR(offset.norm(), bulge, 4.0 * 0x1p-11 * bulge + 1e-18);
    const Eigen::Vector3d centre = model.joint_template().col(pip);
    EXPECT_GT(offset.dot(a.template_vertices.col(v) - centre), 0.0);  // outwards
  }
  EXPECT_EQ(bulging, 8);  // the middle finger's PIP ring
}

}  // namespace
}  // namespace hoikit
