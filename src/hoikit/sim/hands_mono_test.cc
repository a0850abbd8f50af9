// The acceptance checks of the hands-mono world on a reduced default session: seed
// 000's qualitative findings, hoikit against the physical limit and model4, occlusion
// robustness.
#include "hoikit/sim/hands_mono.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace hoikit {
namespace {

double Mre(const RangingEvaluation& e, const std::string& model,
           const std::string& cond) {
  return e.table.Find(model)->by_condition.at(cond).Mre();
}

class HandsMonoBenchmark : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    HandsMonoOptions options;
    options.frames_per_sequence = 20;
    session_ = new HandsMonoSession(SimulateHandsMono(options));
    eval_ = new RangingEvaluation(EvaluateRanging(ToRangingDataset(*session_)));
  }
  static void TearDownTestSuite() {
    delete eval_;
    delete session_;
  }
  static HandsMonoSession* session_;
  static RangingEvaluation* eval_;
};
HandsMonoSession* HandsMonoBenchmark::session_ = nullptr;
RangingEvaluation* HandsMonoBenchmark::eval_ = nullptr;

TEST_F(HandsMonoBenchmark, PrintsTable) {
  for (const char* m : {"model1", "model2", "model3", "model4", "hoikit", "limit"}) {
    const ModelErrors* e = eval_->table.Find(m);
    ASSERT_NE(e, nullptr) << m;
    std::printf("%-7s all %6.3f%% |", m, 100 * e->all.Mre());
    for (const auto& [cm, cell] : e->by_distance)
      std::printf(" %d:%5.2f", cm, 100 * cell.Mre());
    std::printf(" |");
    for (const char* c : kConditionNames)
      std::printf(" %s %5.3f%%", c, 100 * e->by_condition.at(c).Mre());
    std::printf("\n");
  }
}

TEST_F(HandsMonoBenchmark, TruthIsExactAndDeterministic) {
  for (const auto& f : session_->test) {
    EXPECT_NEAR(f.truth.distance, 0.01 * f.truth.condition.distance_cm, 1e-12);
  }
  HandsMonoOptions options;
  options.frames_per_sequence = 20;
  const HandsMonoSession again = SimulateHandsMono(options);
  ASSERT_EQ(again.test.size(), session_->test.size());
  for (std::size_t i = 0; i < again.test.size(); i += 97) {
    EXPECT_EQ(again.test[i].keypoints.hands[0].keypoints[5].pixel,
              session_->test[i].keypoints.hands[0].keypoints[5].pixel);
  }
}

// Seed 000 Table 2: model1 (fixed palm, similar triangles) overestimates more and more
// with distance because the detector's contraction is constant in pixels; Table 2-3:
// model4 beats it everywhere. Margins keep the test about the finding, not the noise.
TEST_F(HandsMonoBenchmark, Model1GrowsWithDistanceAndModel4BeatsItEverywhere) {
  const ModelErrors& m1 = *eval_->table.Find("model1");
  const ModelErrors& m4 = *eval_->table.Find("model4");
  const auto mre = [&](int cm) { return m1.by_distance.at(cm).Mre(); };
  const double near = (mre(20) + mre(30) + mre(40)) / 3.0;
  const double far = (mre(80) + mre(90) + mre(100)) / 3.0;
  EXPECT_GT(far, near + 0.05);  // Table 2: 10.1 % → 21.9 %
  int previous = 0;
  for (const auto& [cm, cell] : m1.by_distance) {
    if (previous > 0) {
      EXPECT_GT(cell.Mre(), mre(previous) - 0.01) << cm << " cm";
    }
    previous = cm;
  }
  // It overestimates, increasingly (the measured mean, as in Table 2).
  EXPECT_GT(m1.by_cell.at(100).at("indoor").MeanMeasured() / 1.0,
            1.05 * m1.by_cell.at(20).at("indoor").MeanMeasured() / 0.2);
  for (const auto& [cm, cells] : m1.by_cell) {
    for (const char* c : kConditionNames) {
      EXPECT_LT(m4.by_cell.at(cm).at(c).Mre(), 0.8 * cells.at(c).Mre())
          << cm << " cm " << c;
    }
  }
}

// hoikit's correction learns the simulated detector's constant-pixel contraction from
// the fit frames (known distances, hands of unknown sizes) alone.
TEST_F(HandsMonoBenchmark, LearnsTheDetectorContraction) {
  const DetectorBias& b = eval_->detector_bias;
  EXPECT_NEAR(b.contraction_px, HandsMonoOptions{}.indoor.bias_px, 0.5);
  const HandsMonoOptions defaults;
  EXPECT_GT(b.frames, 0.9 * (1.0 - defaults.fit_outdoor_fraction) * defaults.fit_frames);
  EXPECT_EQ(b.hands, defaults.fit_subjects);
  // The outdoor fit frames give the outdoor contraction its own fit (it reads high by
  // ~0.2-0.6 px on seeds 0-2: docs/ranging.md).
  const ConditionBias& outdoor = eval_->bias_by_environment.at("outdoor");
  EXPECT_EQ(outdoor.source, "fit");
  EXPECT_NEAR(outdoor.bias.contraction_px, defaults.outdoor.bias_px, 0.8);
  // Without it hoikit drifts with distance like model1, only less.
  RangingEvaluationOptions raw;
  raw.detector_bias_source = DetectorBiasSource::kNone;
  const RangingEvaluation e = EvaluateRanging(ToRangingDataset(*session_), raw);
  const ModelErrors& with = *eval_->table.Find("hoikit");
  const ModelErrors& without = *e.table.Find("hoikit");
  EXPECT_LT(with.by_distance.at(100).Mre(), 0.7 * without.by_distance.at(100).Mre());
  // Estimated online from the test frames alone (no truth, no fit frames), the
  // correction is nearly as good in each environment.
  RangingEvaluationOptions online;
  online.detector_bias_source = DetectorBiasSource::kOnline;
  const RangingEvaluation o = EvaluateRanging(ToRangingDataset(*session_), online);
  EXPECT_EQ(o.bias_by_environment.at("outdoor").source, "online");
  EXPECT_NEAR(o.bias_by_environment.at("outdoor").bias.contraction_px,
              HandsMonoOptions{}.outdoor.bias_px, 1.0);
  for (const char* c : kConditionNames) {
    EXPECT_LT(o.bounds.Find("hoikit", c)->Mre(),
              1.2 * eval_->bounds.Find("hoikit", c)->Mre())
        << c;
  }
  EXPECT_LT(with.by_condition.at("indoor+no_occlusion").Mre(),
            without.by_condition.at("indoor+no_occlusion").Mre());
}

TEST_F(HandsMonoBenchmark, HoikitNearTheLimitAndBelowModel4) {
  // On its own frames, within 1.3x the limit without occlusion and 1.6x with it (the
  // limit knows which occluded keypoints were guessed near their place).
  EXPECT_LE(eval_->bounds.Find("hoikit", "no_occlusion")->Ratio(), 1.3);
  EXPECT_LE(eval_->bounds.Find("hoikit", "occlusion")->Ratio(), 1.6);
  for (const char* c : kConditionNames) {
    EXPECT_LT(Mre(*eval_, "hoikit", c), Mre(*eval_, "model4", c)) << c;
  }
  EXPECT_LE(Mre(*eval_, "hoikit", "occlusion"),
            2.0 * Mre(*eval_, "hoikit", "no_occlusion"));
}

// A lower bound cannot be beaten: in no cell (condition, distance, distance ×
// condition) may any model's MRE fall below the limit of the same frames by more than
// three standard errors of that MRE.
TEST_F(HandsMonoBenchmark, NoModelBeatsTheLimitInAnyCell) {
  for (const char* m : kRangingModelNames) {
    const std::vector<std::string> beaten = eval_->bounds.BeatenCells(m, 3.0);
    std::string cells;
    for (const std::string& c : beaten) {
      const BoundCell& cell = *eval_->bounds.Find(m, c);
      cells += " " + c + " (" + std::to_string(100 * cell.Mre()) + " % < " +
               std::to_string(100 * cell.LimitMean()) + " %)";
    }
    EXPECT_TRUE(beaten.empty()) << m << " beats the limit in" << cells;
    // Nearly every frame a model ranged has a finite limit (the others: a model that
    // ranged from keypoints guessed far off, where the information is nil).
    const BoundCell& all = *eval_->bounds.Find(m, "all");
    EXPECT_LE(all.without_limit, 0.01 * all.frames) << m;
  }
}

// The information-matched limit (ranging/information_bound.h) adds what the estimator
// does not know to the oracle's: frame by frame it is at least the oracle limit, and
// the calibration and contraction terms are there (positive) but small.
TEST_F(HandsMonoBenchmark, InformationMatchedLimitIsAtLeastTheOracle) {
  for (const char* m : kRangingModelNames) {
    const BoundCell& oracle = *eval_->bounds.Find(m, "all");
    const BoundCell& info = *eval_->info_bounds.Find(m, "all");
    ASSERT_EQ(info.limit.size(), oracle.limit.size()) << m;
    for (std::size_t i = 0; i < info.limit.size(); ++i)
      ASSERT_GE(info.limit[i], oracle.limit[i]) << m << " frame " << i;
    EXPECT_LE(info.LimitMean(), 1.5 * oracle.LimitMean()) << m;
  }
  for (double s : eval_->scale_rel_std) {
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 0.01);
  }
  for (const auto& [env, s] : eval_->contraction_std_px) {
    EXPECT_GT(s, 0.0) << env;
    EXPECT_LT(s, 0.5) << env;
  }
}

// hoikit's coverage: a distance for (nearly) every frame with 4 usable palm keypoints.
TEST_F(HandsMonoBenchmark, HoikitRangesEveryFrameWithFourPalmKeypoints) {
  ASSERT_GT(eval_->frames_with_4_palm, 0);
  EXPECT_GE(eval_->ranged_with_4_palm.at("hoikit"), 0.99 * eval_->frames_with_4_palm);
}

}  // namespace
}  // namespace hoikit
