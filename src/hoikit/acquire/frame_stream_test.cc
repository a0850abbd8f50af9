// The live commands' frame source on a video it writes itself (MJPG .avi), a folder of
// images with one that does not decode, and inputs that do not exist.
#include "hoikit/acquire/frame_stream.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/acquire/testing/test_video.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

// A 64x48 grey gradient: a picture whose frames differ by their shift.
cv::Mat Gradient() {
  cv::Mat m(48, 64, CV_8UC3);
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) {
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(4 * x), static_cast<uchar>(5 * y), 90);
    }
  }
  return m;
}

class FrameStreamTest : public ::testing::TestWithParam<bool> {
 protected:
  FrameStreamOptions Options() const {
    FrameStreamOptions o;
    o.prefetch = GetParam();
    return o;
  }
  testing::TempDir dir_;
};

TEST_P(FrameStreamTest, VideoGivesEveryFrameWithTheContainersTimes) {
  const auto video = dir_ / "clip.avi";
  testing::WriteMjpgVideo(video, testing::MovingPhotoFrames(Gradient(), 12, {80, 60}), 25);
  auto stream = OpenFrameStream({FrameStreamInput::Kind::kVideo, video}, Options());
  EXPECT_EQ(stream->FrameSize(), cv::Size(80, 60));
  int n = 0;
  auto previous = std::chrono::steady_clock::time_point::min();
  while (auto f = stream->Next()) {
    EXPECT_EQ(f->index, n);
    EXPECT_NEAR(f->t, n / 25.0, 1e-6);  // 25 frames/s
    EXPECT_EQ(f->bgr.size(), cv::Size(80, 60));
    EXPECT_EQ(f->bgr.type(), CV_8UC3);
    EXPECT_GE(f->captured, previous);
    previous = f->captured;
    ++n;
  }
  EXPECT_EQ(n, 12);
  EXPECT_FALSE(stream->Next());
}

TEST_P(FrameStreamTest, MaxFramesStopsTheStream) {
  const auto video = dir_ / "clip.avi";
  testing::WriteMjpgVideo(video, testing::MovingPhotoFrames(Gradient(), 10, {64, 48}));
  FrameStreamOptions o = Options();
  o.max_frames = 4;
  auto stream = OpenFrameStream({FrameStreamInput::Kind::kVideo, video}, o);
  int n = 0;
  while (stream->Next()) ++n;
  EXPECT_EQ(n, 4);
}

TEST_P(FrameStreamTest, ImageFolderReportsAnUndecodableImageAndGoesOn) {
  cv::imwrite((dir_ / "a.png").string(), Gradient());
  std::ofstream(dir_ / "b.png") << "not a PNG";
  cv::imwrite((dir_ / "c.jpg").string(), Gradient());
  std::ofstream(dir_ / "notes.txt") << "not an image either, and not listed";
  FrameStreamOptions o = Options();
  o.images_fps = 10;
  auto stream = OpenFrameStream({FrameStreamInput::Kind::kImages, dir_.path()}, o);
  auto a = stream->Next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->name, (dir_ / "a.png").string());
  try {
    stream->Next();
    ADD_FAILURE() << "b.png decoded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().file, (dir_ / "b.png").string());
  }
  auto c = stream->Next();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->index, 2);
  EXPECT_DOUBLE_EQ(c->t, 0.2);  // index / images_fps
  EXPECT_FALSE(stream->Next());
}

INSTANTIATE_TEST_SUITE_P(Prefetch, FrameStreamTest, ::testing::Bool());

TEST(FrameStream, MissingInputsAreBadInputNamingThem) {
  testing::TempDir dir;
  const auto missing = dir / "missing.avi";
  try {
    OpenFrameStream({FrameStreamInput::Kind::kVideo, missing});
    ADD_FAILURE() << "opened a missing video";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().file, missing.string());
  }
  std::ofstream(dir / "garbage.avi") << "RIFF but no video";
  EXPECT_THROW(OpenFrameStream({FrameStreamInput::Kind::kVideo, dir / "garbage.avi"}),
               Error);
  try {
    OpenFrameStream({FrameStreamInput::Kind::kImages, dir.path()});
    ADD_FAILURE() << "a folder without images opened";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
}

}  // namespace
}  // namespace hoikit
