// The multi-view hands figures on the default synthetic session, in memory:
// simulate -> synchronise (events + most matches) -> gather -> triangulate -> evaluate.
#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/evaluation.h"
#include "hoikit/sim/hands_multiview_world.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"
#include "hoikit/sync/synchronise.h"

namespace hoikit {
namespace {

struct Pipeline {
  HandsMultiviewWorld world;
  ViewSet views;
  SyncResult sync;
  SyncMatches matches;
  HandBatch batch;
};

Pipeline RunPipeline(const HandsMultiviewOptions& options) {
  Pipeline p;
  p.world = MakeHandsMultiviewWorld(options);
  p.views = ViewSet::FromRig(p.world.rig);
  std::vector<FrameTimes> streams;
  std::vector<std::optional<double>> events;
  std::map<std::string, std::vector<KeypointFrame>> keypoints;
  for (const CameraCapture& capture : p.world.cameras) {
    streams.push_back(capture.times);
    events.push_back(p.world.event_times.at(capture.times.camera));
    keypoints[capture.times.camera] = capture.keypoints;
  }
  p.sync = Synchronise(streams, events, {});
  for (const StreamSync& s : p.sync.streams) p.matches.cameras.push_back(s.camera);
  p.matches.row_time = p.sync.row_time;
  p.matches.row_frames = p.sync.row_frames;
  p.batch = BuildHandBatch(p.views, keypoints, p.matches, {});
  return p;
}

TriangulationTruth Truth(const Pipeline& p) {
  TriangulationTruth truth;
  const CameraCapture& ref = p.world.cameras[p.sync.reference];
  for (std::size_t i = 0; i < p.batch.keys.size(); ++i) {
    const PointKey& key = p.batch.keys[i];
    const int s = key.side == HandSide::kLeft ? 0 : 1;
    const std::int64_t k =
        p.matches.row_frames[key.row][p.sync.reference] + ref.first_true_frame;
    truth.points.push_back(p.world.truth[k][s][key.keypoint]);
    for (const ViewObservation& o : p.batch.batch.Point(i)) {
      const CameraCapture& c = p.world.cameras[o.view];
      const std::int64_t f = p.matches.row_frames[key.row][o.view];
      const auto it = std::find(c.times.frames.begin(), c.times.frames.end(), f);
      const std::size_t index = it - c.times.frames.begin();
      truth.gross.push_back(IsGross(c.labels[index][s][key.keypoint]));
    }
  }
  return truth;
}

TEST(EndToEndTest, DefaultSessionMeetsTheIssueTargets) {
  const Pipeline p = RunPipeline({});
  // Synchronisation: offsets within a tenth of a frame period, every match the same
  // capture instant (the cameras are triggered together), within the tolerance.
  const double ref_offset = p.world.cameras[p.sync.reference].offset_s;
  for (std::size_t c = 0; c < p.world.cameras.size(); ++c) {
    const double error =
        p.sync.streams[c].offset - (p.world.cameras[c].offset_s - ref_offset);
    EXPECT_LT(std::abs(error), 0.1 * p.sync.frame_period) << c;
    EXPECT_LE(p.sync.streams[c].max_mismatch, 0.017);
    for (std::size_t row = 0; row < p.sync.row_frames.size(); ++row) {
      const std::int64_t f = p.sync.row_frames[row][c];
      if (f == kNoFrame) continue;
      EXPECT_EQ(f + p.world.cameras[c].first_true_frame,
                p.sync.row_frames[row][p.sync.reference] +
                    p.world.cameras[p.sync.reference].first_true_frame);
    }
  }
  const BatchTriangulationOptions options;
  const BatchTriangulation result = TriangulateBatch(p.views, p.batch.batch, options);
  const TriangulationEvaluation e = EvaluateTriangulation(
      p.views, p.batch.batch, result, Truth(p), options.point.refinement);
  EXPECT_GT(e.num_points, 10000);
  EXPECT_LE(e.mpjpe_mm, 1.1 * e.oracle_mpjpe_mm);
  EXPECT_GE(e.outlier_rejection, 0.95);
  EXPECT_LE(e.false_rejection, 0.02);
  std::printf("MPJPE %.3f mm, oracle %.3f mm, rejection %.4f, false rejection %.4f\n",
              e.mpjpe_mm, e.oracle_mpjpe_mm, e.outlier_rejection, e.false_rejection);
}

}  // namespace
}  // namespace hoikit
