#include "hoikit/multiview/smooth_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/multiview/anipose_formulation.h"
#include "hoikit/multiview/smooth_evaluation.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/hand_sequence.h"

namespace hoikit {
namespace {

struct Solved {
  testing::HandSequence data;
  BatchTriangulation per_frame;
  SmoothTriangulation smooth;
};

Solved Solve(const testing::HandSequenceOptions& sequence,
             const SmoothTriangulationOptions& options = {}) {
  Solved s{testing::MakeHandSequence(sequence), {}, {}};
  s.per_frame = TriangulateBatch(s.data.views, s.data.hands.batch, {});
  s.smooth = SmoothTriangulate(s.data.views, s.data.hands, s.data.row_time, s.per_frame,
                               options);
  return s;
}

// Mean 3D error (mm) over the points both results have, against the truth.
double MeanErrorMm(const Solved& s, const BatchTriangulation& result) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t p = 0; p < result.points.size(); ++p) {
    if (!result.points[p].ok() || !s.per_frame.points[p].ok()) continue;
    sum += (result.points[p].point_in_rig - *s.data.truth.points[p]).norm();
    ++count;
  }
  return count > 0 ? 1e3 * sum / count : 0.0;
}

TEST(SmoothTriangulationTest, BeatsPerFrameTriangulationAndItsOracle) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 8;
  const Solved s = Solve(sequence);
  const SmoothEvaluation e = EvaluateSmoothTriangulation(
      s.data.views, s.data.hands, s.smooth, s.data.truth, {}, true);
  const double per_frame = MeanErrorMm(s, s.per_frame);
  const double smooth = MeanErrorMm(s, s.smooth.result);
  EXPECT_GT(per_frame, 0.3);
  // Measured 0.54 of the per-frame error and 0.55 of the oracle's (8 views, 2 px, 20 %
  // gross errors).
  EXPECT_LT(smooth, 0.8 * per_frame);
  EXPECT_NEAR(e.refined.mpjpe_mm, smooth, 1e-9);
  EXPECT_LT(e.refined.mpjpe_mm, 0.9 * e.refined.oracle_mpjpe_mm);
  // Points the per-frame triangulation missed (gross errors of 12-30 px pass its first
  // radius, then the second rejects every view) are filled from their neighbours.
  int per_frame_ok = 0;
  for (const RobustPoint& point : s.per_frame.points) per_frame_ok += point.ok();
  EXPECT_EQ(s.smooth.summary.measured_points, per_frame_ok);
  EXPECT_EQ(s.smooth.summary.measured_points + s.smooth.summary.filled_points +
                s.smooth.summary.missing_points,
            60 * kNumHandKeypoints);
  EXPECT_LE(s.smooth.summary.missing_points, 2);
  EXPECT_EQ(s.smooth.summary.hand_frames, 60);
  EXPECT_EQ(s.smooth.summary.segments, 1);
  EXPECT_TRUE(s.smooth.summary.row_times);
  EXPECT_GE(e.refined.outlier_rejection, 0.99);
}

TEST(SmoothTriangulationTest, BoneLengthsAreConstantAndTrue) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 6;
  const Solved s = Solve(sequence);
  const std::vector<std::array<int, 2>> edges = HandLengthEdges(true);
  ASSERT_EQ(edges.size(), 23u);
  ASSERT_EQ(s.smooth.edge_length_m.size(), 1u);
  const std::vector<HandTrackFrame>& frames = s.smooth.tracks[0].frames;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const double true_length =
        (s.data.points[0][edges[e][0]] - s.data.points[0][edges[e][1]]).norm();
    // Within 1 mm of the truth (measured up to 0.56 mm with 6 views over 2 s).
    EXPECT_NEAR(s.smooth.edge_length_m[0][e], true_length, 1e-3) << "edge " << e;
    // The frames' distances stay close to the constant: far closer than the per-frame
    // triangulation's (RMS over the frames where both have the two points).
    double sum = 0.0, per_frame_sum = 0.0;
    int count = 0;
    for (const HandTrackFrame& f : frames) {
      const int a = f.point[edges[e][0]], b = f.point[edges[e][1]];
      const auto& smooth = s.smooth.result.points;
      const auto& per_frame = s.per_frame.points;
      if (!smooth[a].ok() || !smooth[b].ok() || !per_frame[a].ok() ||
          !per_frame[b].ok()) {
        continue;
      }
      const double d = (smooth[a].point_in_rig - smooth[b].point_in_rig).norm();
      const double d0 = (per_frame[a].point_in_rig - per_frame[b].point_in_rig).norm();
      sum += std::pow(d - s.smooth.edge_length_m[0][e], 2);
      per_frame_sum += std::pow(d0 - true_length, 2);
      ++count;
    }
    ASSERT_GT(count, 50);
    const double rms = std::sqrt(sum / count),
                 per_frame_rms = std::sqrt(per_frame_sum / count);
    EXPECT_LT(rms, 1e-3) << "edge " << e;
    EXPECT_LT(rms, 0.5 * per_frame_rms) << "edge " << e;
  }
}

TEST(SmoothTriangulationTest, FillsAGapBracketedByGoodFrames) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 6;
  sequence.gross_fraction = 0.0;  // every other point is triangulated
  sequence.blank_frames = {30, 31};
  const Solved s = Solve(sequence);
  EXPECT_EQ(s.smooth.summary.filled_points, 2 * kNumHandKeypoints);
  EXPECT_EQ(s.smooth.summary.missing_points, 0);
  EXPECT_EQ(s.smooth.summary.skipped_frames, 0);
  // Against the truth, and against linear interpolation of the per-frame points of
  // frames 29 and 32.
  double sum = 0.0, interpolated_sum = 0.0, worst = 0.0;
  for (int f : {30, 31}) {
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const int p = f * kNumHandKeypoints + k;
      EXPECT_FALSE(s.per_frame.points[p].ok());
      ASSERT_TRUE(s.smooth.result.points[p].ok());
      EXPECT_EQ(s.smooth.origin[p], SmoothOrigin::kFilled);
      EXPECT_EQ(s.smooth.result.points[p].num_valid, 0);
      const double error =
          (s.smooth.result.points[p].point_in_rig - s.data.points[f][k]).norm();
      const double w = (f - 29) / 3.0;
      const Eigen::Vector3d interpolated =
          (1 - w) * s.per_frame.points[29 * kNumHandKeypoints + k].point_in_rig +
          w * s.per_frame.points[32 * kNumHandKeypoints + k].point_in_rig;
      sum += error;
      interpolated_sum += (interpolated - s.data.points[f][k]).norm();
      worst = std::max(worst, error);
    }
  }
  const int n = 2 * kNumHandKeypoints;
  // Measured: mean 1.12 mm, worst 2.30 mm; interpolation 1.17 mm (the gap's neighbours
  // carry the per-frame noise either way).
  EXPECT_LT(sum / n, 1.5e-3);
  EXPECT_LT(worst, 3e-3);
  EXPECT_LT(sum, 1.3 * interpolated_sum);
}

TEST(SmoothTriangulationTest, SkipsAndCountsFramesWithoutViewsAtTheEnds) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 4;
  sequence.num_frames = 30;
  sequence.gross_fraction = 0.0;
  sequence.blank_frames = {0, 29};
  SmoothTriangulationOptions options;
  options.max_gap_frames = 3;
  Solved s = Solve(sequence, options);
  EXPECT_EQ(s.smooth.summary.skipped_frames, 2);
  EXPECT_EQ(s.smooth.summary.missing_points, 2 * kNumHandKeypoints);
  EXPECT_EQ(s.smooth.summary.filled_points, 0);
  for (const int p : s.smooth.tracks[0].frames[29].point) {
    EXPECT_EQ(s.smooth.origin[p], SmoothOrigin::kMissing);
    EXPECT_FALSE(s.smooth.result.points[p].ok());
    EXPECT_TRUE(s.smooth.result.points[p].point_in_rig.isZero());
  }
  for (const RobustPoint& point : s.smooth.result.points) {
    EXPECT_TRUE(point.point_in_rig.allFinite());
    EXPECT_TRUE(std::isfinite(point.reprojection_error_px));
  }
  // A gap longer than max_gap_frames is not filled either.
  sequence.blank_frames = {10, 11, 12, 13};
  s = Solve(sequence, options);
  EXPECT_EQ(s.smooth.summary.skipped_frames, 4);
  EXPECT_EQ(s.smooth.summary.filled_points, 0);
}

TEST(SmoothTriangulationTest, SplitsTracksAtLongPauses) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 4;
  sequence.num_frames = 20;
  testing::HandSequence data = testing::MakeHandSequence(sequence);
  for (std::size_t r = 10; r < data.row_time.size(); ++r) data.row_time[r] += 1.0;
  const BatchTriangulation per_frame = TriangulateBatch(data.views, data.hands.batch, {});
  const SmoothTriangulation smooth =
      SmoothTriangulate(data.views, data.hands, data.row_time, per_frame, {});
  EXPECT_EQ(smooth.summary.segments, 2);
  // Rows without increasing times are spaced by frame_interval_s.
  std::vector<double> no_times(data.row_time.size(), 0.0);
  const std::vector<HandTrack> tracks = MakeHandTracks(data.hands, no_times, {});
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_FALSE(tracks[0].row_times);
  EXPECT_NEAR(tracks[0].frames[3].t, 0.1, 1e-12);
}

TEST(SmoothTriangulationTest, AniposeFormulationTakesItsWeightFromTheData) {
  testing::HandSequenceOptions sequence;
  sequence.num_views = 4;
  sequence.num_frames = 30;
  sequence.gross_fraction = 0.0;
  const testing::HandSequence data = testing::MakeHandSequence(sequence);
  const BatchTriangulation per_frame = TriangulateBatch(data.views, data.hands.batch, {});
  const SmoothTriangulationOptions options =
      AniposeLikeOptions(data.hands, data.row_time, per_frame);
  // mean |dx| per frame and axis of this hand is about 1.5 mm: sigma_v = that / (4 dt).
  double sum = 0.0;
  int count = 0;
  for (std::size_t f = 1; f < data.points.size(); ++f) {
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      sum += (data.points[f][k] - data.points[f - 1][k]).cwiseAbs().sum();
      count += 3;
    }
  }
  EXPECT_NEAR(options.velocity_sigma, sum / count / (4.0 / 30.0),
              0.3 * sum / count * 7.5);
  EXPECT_EQ(options.temporal_order, 1);
  EXPECT_FALSE(options.bone_lengths);
  EXPECT_TRUE(options.all_views);
  EXPECT_EQ(options.loss, SmoothLoss::kSoftL1PerAxis);
}

TEST(SmoothTriangulationTest, OptionChecksNameTheOption) {
  const auto message = [](auto&& change) {
    SmoothTriangulationOptions options;
    change(options);
    return testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  };
  using O = SmoothTriangulationOptions;
  EXPECT_NE(message([](O& o) { o.acceleration_sigma = 0.0; }).find("acceleration_sigma"),
            std::string::npos);
  EXPECT_NE(message([](O& o) { o.temporal_order = 3; }).find("temporal_order"),
            std::string::npos);
  EXPECT_NE(message([](O& o) { o.bone_sigma_m = -1.0; }).find("bone_sigma_m"),
            std::string::npos);
  EXPECT_NE(message([](O& o) { o.tracks.max_gap_s = 0.0; }).find("max_gap_s"),
            std::string::npos);
  SmoothLoss loss;
  EXPECT_TRUE(ParseSmoothLoss("cauchy", &loss));
  EXPECT_EQ(loss, SmoothLoss::kCauchy);
  EXPECT_FALSE(ParseSmoothLoss("l2", &loss));
}

}  // namespace
}  // namespace hoikit
