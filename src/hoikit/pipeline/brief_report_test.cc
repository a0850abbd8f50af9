// The one-paragraph brief reports of the sync, hands, range and eval stages' summaries,
// on summaries with known figures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/pipeline/eval_fields_stage.h"
#include "hoikit/pipeline/eval_hand_stage.h"
#include "hoikit/pipeline/eval_object_stage.h"
#include "hoikit/pipeline/hands_detect_stage.h"
#include "hoikit/pipeline/hands_import_stage.h"
#include "hoikit/pipeline/hands_triangulate_stage.h"
#include "hoikit/pipeline/range_calibrate_stage.h"
#include "hoikit/pipeline/range_eval_stage.h"
#include "hoikit/pipeline/range_stream_stage.h"
#include "hoikit/pipeline/sync_stage.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

SyncSummary TwoCameraSync() {
  SyncSummary s;
  StreamSync a, b;
  a.camera = "cam0";
  b.camera = "cam1";
  b.offset = 0.004;
  b.offset_from_event = true;
  b.out_of_order = 2;
  b.max_mismatch = 0.0015;
  s.result.streams = {a, b};
  s.result.row_time = {0.0, 0.1, 0.2};
  s.result.frame_period = 0.1;
  s.tolerance_s = 0.017;
  return s;
}

TEST(SyncBriefReport, CamerasRowsMismatchAndTruth) {
  SyncSummary s = TwoCameraSync();
  EXPECT_EQ(s.BriefReport(),
            "Sync: 2 cameras, 3 rows, reference cam0, frame period 0.1000 s, tolerance "
            "0.017 s; largest mismatch 1.500 ms, 2 frames out of order; 1 of 2 offsets "
            "from a shared event.");
  s.result.period_ambiguous = true;
  s.truth = SyncTruthErrors{{0.0, 0.0002}, 0.0002, 0.001, 4, 1};
  EXPECT_THAT(s.BriefReport(), HasSubstr("(offsets known modulo the frame period)"));
  EXPECT_THAT(s.BriefReport(),
              HasSubstr("Ground truth: offset error <= 0.200 ms, 1 of 4 matched pairs "
                        "wrong, true gap <= 1.000 ms."));
}

TEST(HandsImportBriefReport, CountsAndTimes) {
  HandsImportSummary s;
  s.format_name = "openpose";
  s.camera = "left";
  s.frames = 12;
  s.hands = 20;
  s.skipped = {{3, "not JSON"}};
  s.keypoints_outside_image = 5;
  s.out = "k/left.jsonl";
  EXPECT_EQ(s.BriefReport(),
            "Hands import (openpose): camera left, 12 frames, 20 hands, 1 records "
            "skipped, 5 keypoints outside the image kept as not detected, without "
            "times -> k/left.jsonl.");
}

TEST(HandsDetectBriefReport, FramesHandsAndSpeed) {
  HandsDetectSummary s;
  s.frames = 4;
  s.frames_with_hands = 3;
  s.hands = 5;
  s.unreadable = {"a.png"};
  s.palm_detector_runs = 2;
  s.landmark_runs = 6;
  s.model = ModelComplexity::kLite;
  s.tracking = true;
  s.seconds = 0.1;
  s.out = "-";
  EXPECT_DOUBLE_EQ(s.MsPerFrame(), 25.0);
  EXPECT_FALSE(s.AllUnreadable());
  EXPECT_EQ(s.BriefReport(),
            "Hands detect (lite model, tracking): 4 frames, 3 with hands, 5 hands; 1 "
            "unreadable; palm detector on 2 frames, 6 landmark runs; 25.0 ms per frame "
            "-> -.");
  HandsDetectSummary none;
  none.unreadable = {"b.png"};
  EXPECT_TRUE(none.AllUnreadable());
}

TEST(HandsTriangulateBriefReport, PointsViewsAndTruth) {
  HandsTriangulateSummary s;
  s.sync_source = "timestamps";
  s.cameras = {"cam0", "cam1", "cam2"};
  s.rows = 10;
  s.triangulation.num_points = 420;
  s.triangulation.num_ok = 400;
  s.triangulation.num_too_few_views = 15;
  s.triangulation.num_no_consensus = 5;
  s.triangulation.num_observations = 1000;
  s.triangulation.num_valid_observations = 900;
  s.triangulation.seconds = 0.01;
  s.threads = 2;
  EXPECT_DOUBLE_EQ(s.ValidFraction(), 0.9);
  EXPECT_DOUBLE_EQ(s.KeypointsPerSecond(), 42000.0);
  EXPECT_EQ(s.BriefReport(),
            "Hands triangulate (ransac): 3 cameras, 10 rows synchronised by timestamps; "
            "400 of 420 points triangulated (15 too few views, 5 no consensus), 90.0 % "
            "of 1000 views valid; 42000 keypoints/s on 2 threads.");
  TriangulationEvaluation e;
  e.num_points = 390;
  e.mpjpe_mm = 4.5;
  e.oracle_mpjpe_mm = 4.0;
  e.outlier_rejection = 0.95;
  e.false_rejection = 0.01;
  s.evaluation = e;
  EXPECT_THAT(s.BriefReport(),
              HasSubstr("Ground truth: MPJPE 4.500 mm (oracle 4.000 mm) over 390 points, "
                        "outliers rejected 95.0 %, good views rejected 1.00 %."));
}

TEST(RangeStreamBriefReport, Counts) {
  RangeStreamSummary s{10, 8, 1};
  EXPECT_EQ(s.BriefReport(),
            "Range stream: 10 frames, 8 with a distance, 1 lines skipped.");
  RangeStreamOptions options;
  EXPECT_EQ(options.ModelName(), "hoikit");
  options.paper_model = 3;
  EXPECT_EQ(options.ModelName(), "model3");
  options.paper_model = 5;
  EXPECT_THROW(options.Check(), Error);
}

TEST(RangeCalibrateBriefReport, SubjectAndFit) {
  RangeCalibrateSummary s;
  PalmCalibration subject;
  subject.layout.fill(Eigen::Vector3d::Zero());
  subject.side = HandSide::kRight;
  subject.frames = 61;
  subject.distance = 0.4;
  subject.triangle = {0.057, 0.076, 0.088};
  s.calibration.subject = subject;
  s.out = "cal.json";
  EXPECT_EQ(
      s.BriefReport(),
      "Range calibrate: right hand from 61 frames at 0.400 m, sigma (5-17) 57.0 mm, "
      "mu (0-17) 76.0 mm, eta (0-5) 88.0 mm; no fit frames: detector size bias not "
      "corrected -> cal.json.");
  PaperRangingParams paper;
  paper.snn = PolynomialModel{};
  paper.snn->degree = 3;
  s.calibration.paper = paper;
  s.detector_bias.contraction_px = 3.5;
  s.detector_bias.std_error_px = 0.25;
  s.detector_bias.frames = 200;
  s.detector_bias.hands = 6;
  EXPECT_THAT(s.BriefReport(),
              HasSubstr("; SNN degree 3, detector contraction 3.50 +- 0.25 px (200 "
                        "frames, 6 hands) -> cal.json."));
  RangeCalibrateOptions options;
  EXPECT_THROW(options.Check(), Error);  // distance_m must be > 0
}

TEST(RangeEvalBriefReport, ModelsAndLimit) {
  RangeEvalSummary s;
  s.session = "hm";
  s.evaluation.test_frames = 4;
  const FrameCondition c{};
  s.evaluation.table.AddEstimate("hoikit", c, 0.21, 0.20);
  s.evaluation.table.AddMissing("hoikit", c);
  s.evaluation.table.AddExpected("limit", c, 0.01);
  EXPECT_EQ(s.BriefReport(),
            "Range eval hm: 4 test frames, detector contraction 0.00 +- 0.00 px; MRE "
            "hoikit 5.00 % (1 of 2 frames), limit 1.00 % (1 of 1 frames).");
}

TEST(EvalHandBriefReport, KeypointsAndVertices) {
  EvalHandSummary s;
  s.format = HandBenchmark::kHo3d;
  s.eval.num_frames = 10;
  s.eval.num_evaluated = 9;
  s.eval.failed_frames = {4};
  s.eval.keypoints.mean = 0.012;
  s.eval.keypoints.auc = 0.8;
  s.eval.keypoints_pa.mean = 0.008;
  s.eval.keypoints_pa.auc = 0.85;
  EXPECT_EQ(s.BriefReport(),
            std::string("Eval hand (ho3d): 10 frames, 9 evaluated, 1 failed; MPJPE 12.00 "
                        "mm (AUC 0.8000), PA-MPJPE 8.00 mm (AUC 0.8500), PA alignment ") +
                PaConventionName(PaConvention::kReflectionAllowed) + ".");
  s.eval.vertices_pa = PointErrorSummary{};
  s.eval.vertices_pa->mean = 0.009;
  s.eval.fscore_thresholds = {0.005};
  s.eval.fscore = {0.6};
  EXPECT_THAT(s.BriefReport(), HasSubstr(", PA-MPVPE 9.00 mm, F@5mm 0.6000."));
  EXPECT_EQ(HandBenchmarkName(HandBenchmark::kDexYcb), "dexycb");
}

TEST(EvalObjectBriefReport, AllInstances) {
  EvalObjectSummary s;
  s.eval.all.instances = 8;
  s.eval.all.missing = 1;
  s.eval.all.adds_auc = 0.9;
  s.eval.all.add_auc = 0.8;
  s.eval.all.adds_below_2cm = 0.75;
  s.eval.all.add_below_2cm = 0.5;
  s.eval.all.add_or_adds_01d = 0.625;
  s.eval.all.mean_translation_error = 0.012;
  s.eval.per_object[1] = s.eval.all;
  EXPECT_EQ(s.BriefReport(),
            "Eval object: 8 instances of 1 objects, 1 without a finite estimate; ADD-S "
            "AUC 90.00 %, ADD AUC 80.00 %, ADD-S < 2 cm 75.00 %, ADD < 2 cm 50.00 %, "
            "ADD(-S)-0.1D 62.50 %; mean errors 0.00 deg, 12.00 mm; 0 failures.");
}

TEST(EvalFieldsBriefReport, PerField) {
  EvalFieldsSummary s;
  s.frames = 3;
  s.fps = 30.0;
  FieldErrors& rt = s.fields["rt"];
  rt.error_sum = 0.006;
  rt.frames = 2;
  rt.failed = {2};
  rt.accel.mean = 1.25;
  rt.accel.count = 1;
  EXPECT_DOUBLE_EQ(rt.MeanDistanceError(), 0.003);
  EXPECT_EQ(s.BriefReport(),
            "Eval fields: 3 frames at 30.0 fps; rt: MDE 3.00 mm, acceleration error 1.25 "
            "m/s^2, 1 failed.");
  EXPECT_THAT(s.BriefReport(), Not(HasSubstr("nan")));
}

}  // namespace
}  // namespace hoikit
