#include "hoikit/hand/keypoint_jacobian.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/hand_mesh_models.h"

namespace hoikit {
namespace {

// Full pose (48), betas (10), translation (3): the closed-form derivatives against
// Ceres Jets through the templated forward pass (which a test of mesh_skinning_test.cc
// checks against central differences).
constexpr int kKeypointParameters = kMeshFullPoseDims + 10 + 3;
using KeypointJet = ceres::Jet<double, kKeypointParameters>;

void ExpectDerivativesMatchJets(const HandMeshModel& model, double scale) {
  std::srand(11);
  Eigen::Matrix<double, kKeypointParameters, 1> x =
      scale * Eigen::Matrix<double, kKeypointParameters, 1>::Random();
  x.tail<3>() << 0.05, -0.02, 0.3;
  x.segment<3>(3 * 5).setZero();  // one joint exactly at zero (the series branch)
  std::array<KeypointJet, kKeypointParameters> jets;
  for (int i = 0; i < kKeypointParameters; ++i) jets[i] = KeypointJet(x(i), i);
  const PosedHandSkeleton<KeypointJet> skeleton =
      PoseHandSkeleton(model, jets.data(), jets.data() + 48, jets.data() + 58);
  const auto expected = PosedHandKeypoints(model, skeleton, jets.data() + 48);
  const HandKeypointDerivatives d =
      PosedHandKeypointDerivatives(model, x.data(), x.data() + 48, x.data() + 58);
  ASSERT_EQ(d.d_shape.cols(), 10);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    for (int c = 0; c < 3; ++c) {
      const KeypointJet& e = expected[k](c);
      ASSERT_NEAR(d.keypoints[k](c), e.a, 1e-15) << "keypoint " << k;
      for (int i = 0; i < kKeypointParameters; ++i) {
        const double got = i < 48    ? d.d_full_pose(3 * k + c, i)
                           : i < 58 ? d.d_shape(3 * k + c, i - 48)
                                    : (i - 58 == c ? 1.0 : 0.0);
        ASSERT_NEAR(got, e.v(i), 1e-12)
            << "keypoint " << k << " coordinate " << c << " parameter " << i;
      }
    }
  }
}

TEST(KeypointDerivatives, MatchJetsOnTheStandIn) {
  ExpectDerivativesMatchJets(HandMeshModel(StandInHandArrays(HandSide::kRight)), 0.4);
  ExpectDerivativesMatchJets(HandMeshModel(StandInHandArrays(HandSide::kLeft)), 1.2);
}

TEST(KeypointDerivatives, MatchJetsOnDenseManoSizedModels) {
  ExpectDerivativesMatchJets(HandMeshModel(testing::RandomManoSizedArrays(2)), 0.4);
  ExpectDerivativesMatchJets(HandMeshModel(testing::RandomManoSizedArrays(3, 4)), 0.8);
}

}  // namespace
}  // namespace hoikit
