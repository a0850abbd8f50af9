// Half-precision pose blend shapes (pose_dirs_half.h): the rounding against IEEE half's
// known encodings, the rounded posedirs against the exact ones and their bound, and
// the largest vertex movement over random poses.
#include "hoikit/hand/pose_dirs_half.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/testing/hand_mesh_models.h"

namespace hoikit {
namespace {

std::uint16_t HalfBits(double y) {
  std::uint16_t bits = 0;
  EXPECT_TRUE(EncodeHalf(y, &bits)) << y;
  return bits;
}

TEST(PoseDirsHalf, RoundsAndEncodesAsIeeeHalf) {
  EXPECT_EQ(RoundToHalf(1.0 + std::ldexp(1.0, -11)), 1.0);  // a tie, to even
  EXPECT_EQ(RoundToHalf(1.0 + 3 * std::ldexp(1.0, -11)), 1.0 + std::ldexp(1.0, -9));
  EXPECT_EQ(RoundToHalf(std::ldexp(1.0, -25)), 0.0);                      // a tie
  EXPECT_EQ(RoundToHalf(3 * std::ldexp(1.0, -25)), std::ldexp(1.0, -23));  // subnormal
  EXPECT_EQ(RoundToHalf(-0.1), -0.0999755859375);
  EXPECT_EQ(HalfBits(1.0), 0x3C00);
  EXPECT_EQ(HalfBits(-2.0), 0xC000);
  EXPECT_EQ(HalfBits(65504.0), 0x7BFF);
  EXPECT_EQ(HalfBits(std::ldexp(1.0, -14)), 0x0400);  // the smallest normal
  EXPECT_EQ(HalfBits(std::ldexp(1.0, -24)), 0x0001);  // the smallest subnormal
  EXPECT_EQ(HalfBits(-0.0999755859375), 0xAE66);
  std::uint16_t bits = 0;
  EXPECT_FALSE(EncodeHalf(0.1, &bits));      // not a half
  EXPECT_FALSE(EncodeHalf(65536.0, &bits));  // too large
}

RowMatrixXd ExactPoseDirs(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, scale);
  RowMatrixXd m(3 * 778, kMeshPoseFeatures);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

TEST(PoseDirsHalf, EachValueWithinHalfAnUlpOfItsGroupsScale) {
  const RowMatrixXd exact = ExactPoseDirs(3, 0.002);
  const RowMatrixXf rounded = RoundPoseDirsToHalf(exact);
  for (Eigen::Index first = 0; first < exact.rows(); first += kHandMeshBlockRows) {
    const Eigen::Index rows = std::min<Eigen::Index>(kHandMeshBlockRows, exact.rows() - first);
    for (int p = 0; p < kMeshPoseFeatures; ++p) {
      const double largest = exact.block(first, p, rows, 1).cwiseAbs().maxCoeff();
      // 2^-11 of the group's binade 2^e <= largest: half an ulp of its largest values.
      const double half_ulp = std::ldexp(1.0, std::ilogb(largest) - 11);
      for (Eigen::Index r = 0; r < rows; ++r) {
        ASSERT_LE(std::fabs(rounded(first + r, p) - exact(first + r, p)), half_ulp);
      }
    }
  }
  // Rounding again changes nothing, and the model's blocks hold them as halves.
  EXPECT_EQ(RoundPoseDirsToHalf(rounded.cast<double>()), rounded);
  HandMeshArrays arrays = testing::RandomManoSizedArrays(4, 4);
  EXPECT_TRUE(HandMeshModel(arrays).blocks().has_half());
  arrays.pose_dirs(5, 7) = 0.1f;  // not a half of its group's scale
  EXPECT_FALSE(HandMeshModel(arrays).blocks().has_half());
}

// A vertex's movement by the rounding: skinning's blended rotation applied to the
// change of its pose offset, (sum_j w_vj R_j) (posedirs' change) f; the shape does not
// enter (the pose features and rotations depend on the pose alone).
TEST(PoseDirsHalf, VerticesMoveLessThanTheBoundOverRandomPoses) {
  const RowMatrixXd exact = ExactPoseDirs(5, 0.002);
  HandMeshArrays arrays = testing::RandomManoSizedArrays(5, 4);
  arrays.pose_dirs = RoundPoseDirsToHalf(exact);
  const HandMeshModel model(arrays);
  const RowMatrixXd change = arrays.pose_dirs.cast<double>() - exact;
  const double bound = PoseDirsRoundingBound(exact, arrays.pose_dirs);
  std::mt19937 rng(6);
  std::normal_distribution<double> beta(0.0, 1.0);
  constexpr int kPoses = 1000;
  for (const double range : {0.3, 1.0}) {  // radians, every axis-angle component
  std::uniform_real_distribution<double> angle(-range, range);
  double worst = 0.0;
  for (int i = 0; i < kPoses; ++i) {
    Eigen::VectorXd pose(kMeshFullPoseDims), shape(model.num_shape());
    for (Eigen::Index k = 0; k < pose.size(); ++k) pose(k) = angle(rng);
    for (Eigen::Index k = 0; k < shape.size(); ++k) shape(k) = beta(rng);
    const Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    const PosedHandSkeleton<double> s =
        PoseHandSkeleton(model, pose.data(), shape.data(), translation.data());
    const Eigen::VectorXd offsets = change * s.pose_feature;
    for (int v = 0; v < model.num_vertices(); ++v) {
      Eigen::Matrix3d blended = Eigen::Matrix3d::Zero();
      for (int j = 0; j < kMeshJoints; ++j)
        blended += arrays.skinning_weights(j, v) * s.rotations[j];
      worst = std::max(worst, (blended * offsets.segment<3>(3 * v)).norm());
    }
  }
  std::printf("half posedirs (random, 2 mm per unit feature): bound %.3g m, largest "
              "movement over %d random poses within +-%.1f rad %.3g m\n",
              bound, kPoses, range, worst);
  EXPECT_GT(worst, 0.0);
  EXPECT_LE(worst, bound);
  EXPECT_LT(worst, 5e-5);  // far below a millimetre (the model's own accuracy)
  }
}

}  // namespace
}  // namespace hoikit
