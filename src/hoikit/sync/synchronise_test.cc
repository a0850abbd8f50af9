#include "hoikit/sync/synchronise.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

constexpr double kPeriod = 1.0 / 30.0;

// A camera triggered with all others at k * period (true time), started at frame
// `first`, stamping with its clock offset and Gaussian jitter; frames in `drop` lost.
FrameTimes Stream(const std::string& name, double offset, int first, int count,
                  double jitter, unsigned seed, const std::vector<int>& drop = {}) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, jitter);
  FrameTimes times;
  times.camera = name;
  for (int k = 0; k < count; ++k) {
    if (std::find(drop.begin(), drop.end(), k) != drop.end()) continue;
    times.frames.push_back(k);
    times.t.push_back((first + k) * kPeriod + offset + noise(rng));
  }
  return times;
}

TEST(SynchroniseTest, RecoversOffsetsFromAnEventAndMatchesWithinTolerance) {
  const std::vector<double> offsets = {0.0, 0.0731, -0.0412, 1.5};
  std::vector<FrameTimes> streams;
  std::vector<std::optional<double>> events;
  const int event_true_frame = 40;
  for (int c = 0; c < 4; ++c) {
    const int first = 3 * c;  // cameras start at different moments
    streams.push_back(Stream("cam" + std::to_string(c), offsets[c], first, 200, 0.001,
                             c + 1,
                             c == 2 ? std::vector<int>{10, 11, 50} : std::vector<int>{}));
    // The event is seen in the same true frame by all (hardware-triggered) cameras.
    events.push_back(event_true_frame * kPeriod + offsets[c]);
  }
  const SyncResult result = Synchronise(streams, events, {});
  EXPECT_FALSE(result.period_ambiguous);
  EXPECT_NEAR(result.frame_period, kPeriod, 1e-3);
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(result.streams[c].offset, offsets[c], 0.1 * kPeriod / 10) << c;
    EXPECT_LE(result.streams[c].max_mismatch, 0.017);
  }
  EXPECT_EQ(result.streams[2].dropped,
            6);  // its last 6 frames follow the reference's end
  // Every row pairs frames of the same true capture instant: true frame = first + k.
  for (std::size_t row = 0; row < result.row_time.size(); ++row) {
    const std::int64_t true_frame = result.row_frames[row][0];
    for (int c = 1; c < 4; ++c) {
      const std::int64_t f = result.row_frames[row][c];
      if (f == kNoFrame) continue;
      EXPECT_EQ(f + 3 * c, true_frame) << row << " " << c;
    }
  }
  // cam2 lost frames 10, 11, 50 and starts 6 frames later: those rows miss it.
  EXPECT_EQ(result.streams[2].missing, 6 + 3);
}

TEST(SynchroniseTest, WithoutEventsOffsetsAreKnownModuloThePeriod) {
  std::vector<FrameTimes> streams = {Stream("a", 0.0, 0, 100, 0.0005, 1),
                                     Stream("b", 0.0123, 0, 100, 0.0005, 2)};
  const SyncResult result = Synchronise(streams, {}, {});
  EXPECT_TRUE(result.period_ambiguous);
  EXPECT_NEAR(result.streams[1].offset, 0.0123, 0.001);
  EXPECT_EQ(result.streams[1].matched, 100);
}

TEST(SynchroniseTest, OutOfOrderFramesAreSortedAndCounted) {
  FrameTimes a = Stream("a", 0.0, 0, 50, 0.0, 1);
  FrameTimes b = Stream("b", 0.0, 0, 50, 0.0, 2);
  std::swap(b.t[10], b.t[11]);
  std::swap(b.frames[10], b.frames[11]);
  std::swap(b.t[20], b.t[30]);
  std::swap(b.frames[20], b.frames[30]);
  const SyncResult result = Synchronise({a, b}, {}, {});
  EXPECT_EQ(result.streams[0].out_of_order, 0);
  EXPECT_GE(result.streams[1].out_of_order, 2);
  for (std::size_t row = 0; row < result.row_frames.size(); ++row) {
    EXPECT_EQ(result.row_frames[row][1], result.row_frames[row][0]);
  }
}

TEST(SynchroniseTest, FramesBeyondTheToleranceAreDroppedNotMatched) {
  FrameTimes a = Stream("a", 0.0, 0, 30, 0.0, 1);
  FrameTimes b = Stream("b", 0.0, 0, 30, 0.0, 2);
  b.t[5] += 0.01;  // 10 ms late: beyond the 5 ms tolerance of frames 5 and 6
  SyncOptions options;
  options.estimate_offsets = false;
  options.tolerance = 0.005;
  const SyncResult result = Synchronise({a, b}, {}, options);
  EXPECT_EQ(result.streams[1].dropped, 1);
  EXPECT_EQ(result.row_frames[5][1], kNoFrame);
  EXPECT_LE(result.streams[1].max_mismatch, 0.005);
}

TEST(SynchroniseTest, RefusesAnEmptyReference) {
  FrameTimes a;
  a.camera = "a";
  EXPECT_THROW(Synchronise({a}, {}, {}), Error);
}

TEST(SyncOptions, CheckNamesTheBadOption) {
  EXPECT_NO_THROW(SyncOptions{}.Check());
  SyncOptions options;
  options.tolerance = 0.0;
  const std::string message =
      testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  EXPECT_NE(message.find("SyncOptions::tolerance"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
