// hoikit's linear blend skinning (hand/mesh_skinning.h) against an independent numpy
// implementation of MANO's formulas (tools/mano/lbs_reference.py), on model files
// written by hoikit's writer: the stand-in (both hands) and a random model with MANO's
// array sizes. Runs Debian's /usr/bin/python3; skips when it or numpy is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "hoikit/hand/mesh_block_sums.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/io/hands/hand_mesh_file.h"
#include "hoikit/testing/hand_mesh_models.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

struct NumpyCase {
  HandPoseSpace space;
  HandMeshParameters parameters;
};

std::vector<NumpyCase> RandomCases(const HandMeshModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto vector = [&](int n, double scale) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = scale * normal(rng);
    return v;
  };
  std::vector<NumpyCase> cases;
  for (const int pca : {0, 6, 45, 0}) {
    for (const bool flat : {false, true}) {
      NumpyCase c;
      c.space.pca_components = pca;
      c.space.flat_hand_mean = flat;
      c.parameters.global_rotation = vector(3, 1.2);
      c.parameters.hand_pose = vector(c.space.hand_pose_size(), pca == 0 ? 0.6 : 1.5);
      c.parameters.shape = vector(model.num_shape(), 1.5);
      c.parameters.translation = vector(3, 0.3);
      cases.push_back(c);
    }
  }
  return cases;
}

nlohmann::json CasesJson(const std::vector<NumpyCase>& cases) {
  nlohmann::json list = nlohmann::json::array();
  const auto values = [](const auto& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  for (const NumpyCase& c : cases) {
    list.push_back({{"global_rotation", values(c.parameters.global_rotation)},
                    {"hand_pose", values(c.parameters.hand_pose)},
                    {"pca_components", c.space.pca_components},
                    {"flat_hand_mean", c.space.flat_hand_mean},
                    {"betas", values(c.parameters.shape)},
                    {"translation", values(c.parameters.translation)}});
  }
  return {{"cases", list}};
}

double MaxDifference(const nlohmann::json& points, const Eigen::Matrix3Xd& expected) {
  EXPECT_EQ(points.size(), static_cast<std::size_t>(expected.cols()));
  double worst = 0.0;
  for (std::size_t i = 0;
       i < points.size() && i < static_cast<std::size_t>(expected.cols()); ++i) {
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, std::abs(points[i][k].get<double>() - expected(k, i)));
    }
  }
  return worst;
}

template <std::size_t N>
Eigen::Matrix3Xd Columns(const std::array<Eigen::Vector3d, N>& points) {
  Eigen::Matrix3Xd m(3, N);
  for (std::size_t i = 0; i < N; ++i) m.col(i) = points[i];
  return m;
}

class HandMeshNumpyTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    const char* source = std::getenv("HOIKIT_SOURCE_DIR");
    if (source == nullptr)
      GTEST_SKIP() << "HOIKIT_SOURCE_DIR is not set (run with ctest)";
    script_ = std::filesystem::path(source) / "tools/mano/lbs_reference.py";
    if (!std::filesystem::exists(kPython) ||
        std::system((std::string(kPython) + " -c 'import numpy' 2>/dev/null").c_str()) !=
            0) {
      GTEST_SKIP() << kPython << " with numpy is needed (Debian's python3-numpy)";
    }
  }
  std::filesystem::path script_;
};

TEST_P(HandMeshNumpyTest, SkinningAgreesWithNumpyToAPicometre) {
  const HandMeshArrays arrays = GetParam() == 0   ? StandInHandArrays(HandSide::kRight)
                                : GetParam() == 1 ? StandInHandArrays(HandSide::kLeft)
                                                  : testing::RandomManoSizedArrays(7);
  const HandMeshModel model(arrays);
  const testing::TempDir dir;
  WriteHandMeshFile(dir / "model.hkm", arrays);
  const std::vector<NumpyCase> cases = RandomCases(model, 11 + GetParam());
  std::ofstream(dir / "cases.json") << CasesJson(cases).dump();
  const std::string command =
      std::string(kPython) + " " + script_.string() + " " + (dir / "model.hkm").string() +
      " " + (dir / "cases.json").string() + " " + (dir / "out.json").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const nlohmann::json out =
      nlohmann::json::parse(testing::ReadText(dir / "out.json"))["cases"];
  ASSERT_EQ(out.size(), cases.size());
  // The formulas in double precision (the plain-loop kernels); the faster kernels are
  // held to them in hand/mesh_vertices_test.cc (AVX-512's float32 sums on
  // half-precision blend shapes differ by ~1e-9 m).
  const std::string_view best = HandMeshBlockSumsVariant();
  UseHandMeshBlockSumsVariant("generic");
  double worst = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const PosedHandMesh posed = PoseHandMesh(model, cases[i].space, cases[i].parameters);
    worst = std::max({worst, MaxDifference(out[i]["vertices"], posed.vertices),
                      MaxDifference(out[i]["joints"], Columns(posed.joints)),
                      MaxDifference(out[i]["keypoints"], Columns(posed.keypoints))});
  }
  UseHandMeshBlockSumsVariant(best);
  RecordProperty("max_difference_m", std::to_string(worst));
  EXPECT_LT(worst, 1e-12) << "largest difference " << worst << " m";
  std::printf("largest difference from numpy: %.3g m over %zu poses\n", worst,
              cases.size());
}

INSTANTIATE_TEST_SUITE_P(Models, HandMeshNumpyTest, ::testing::Values(0, 1, 2),
                         [](const auto& info) {
                           return info.param == 0   ? std::string("StandInRight")
                                  : info.param == 1 ? std::string("StandInLeft")
                                                    : std::string("RandomManoSized");
                         });

}  // namespace
}  // namespace hoikit
