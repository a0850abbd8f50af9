#include "hoikit/acquire/frame_stream.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <utility>
#include <vector>

#include "hoikit/acquire/folder_camera.h"
#include "hoikit/acquire/frame_prefetch.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/image_file.h"

namespace hoikit {

std::string FrameStreamInput::Describe() const {
  switch (kind) {
    case Kind::kVideo: return "video " + path.string();
    case Kind::kCamera: return "camera " + std::to_string(camera_index);
    case Kind::kImages: return "images " + path.string();
  }
  return {};
}

void FrameStreamOptions::Check() const {
  HOIKIT_CHECK_OPTION(FrameStreamOptions, max_frames, max_frames >= 0);
  HOIKIT_CHECK_OPTION(FrameStreamOptions, images_fps, images_fps > 0);
  HOIKIT_CHECK_OPTION(FrameStreamOptions, prefetch_frames, prefetch_frames >= 1);
}

namespace {

using Clock = std::chrono::steady_clock;

// What every source shares: the frame count, the limit and the first frame, read at
// opening so that the size is known, handed out by the first Next().
class CountedStream : public FrameStream {
 public:
  CountedStream(std::string description, long max_frames)
      : description_(std::move(description)), max_frames_(max_frames) {}

  std::optional<StreamFrame> Next() final {
    if (max_frames_ > 0 && next_index_ >= max_frames_) return std::nullopt;
    // The index moves on even when Read throws: the next call reads the next frame.
    const std::int64_t index = next_index_++;
    if (index == 0 && first_) {
      std::optional<StreamFrame> frame = std::move(first_);
      first_.reset();
      return frame;
    }
    return Read(index);
  }
  cv::Size FrameSize() const final { return size_; }
  std::string Describe() const final { return description_; }

 protected:
  // Reads frame `index` (its index, t and captured filled in), or nullopt at the end.
  virtual std::optional<StreamFrame> Read(std::int64_t index) = 0;
  // Reads the first frame; false when there is none.
  bool ReadFirst() {
    first_ = Read(0);
    if (first_) size_ = first_->bgr.size();
    return first_.has_value();
  }

 private:
  std::string description_;
  long max_frames_;
  std::int64_t next_index_ = 0;
  std::optional<StreamFrame> first_;
  cv::Size size_;
};

class CaptureStream : public CountedStream {
 public:
  CaptureStream(const FrameStreamInput& input, long max_frames)
      : CountedStream(input.Describe(), max_frames),
        live_(input.kind == FrameStreamInput::Kind::kCamera) {
    if (live_) {
      if (!capture_.open(input.camera_index) || !ReadFirst()) {
        ThrowIo("cannot open camera " + std::to_string(input.camera_index) +
                    " or it delivers no frame",
                {}, "check that the device exists (/dev/video*) and is not in use");
      }
      return;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(input.path, ec) ||
        !capture_.open(input.path.string()) || !ReadFirst()) {
      ThrowBadInput("cannot open the video or it has no frame",
                    ErrorLocation(input.path.string()),
                    "check the path and that OpenCV's video backends decode the file "
                    "(MJPG in .avi always works)");
    }
  }

 protected:
  std::optional<StreamFrame> Read(std::int64_t index) override {
    StreamFrame frame;
    if (!capture_.read(frame.bgr) || frame.bgr.empty()) {
      if (live_ && index > 0) {
        ThrowIo("camera stopped delivering frames", {}, "check the device and its cable");
      }
      return std::nullopt;
    }
    frame.captured = Clock::now();
    frame.index = index;
    if (index == 0) start_ = frame.captured;
    if (live_) {
      frame.t = std::chrono::duration<double>(frame.captured - start_).count();
    } else {
      const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      frame.t = ms > 0 || index == 0 || fps <= 0 ? ms / 1000.0
                                                 : static_cast<double>(index) / fps;
    }
    if (frame.bgr.channels() == 1) cv::cvtColor(frame.bgr, frame.bgr, cv::COLOR_GRAY2BGR);
    return frame;
  }

 private:
  bool live_;
  cv::VideoCapture capture_;
  Clock::time_point start_;
};

class ImageFolderStream : public CountedStream {
 public:
  ImageFolderStream(const FrameStreamInput& input, const FrameStreamOptions& options)
      : CountedStream(input.Describe(), options.max_frames),
        files_(ListImageFiles(input.path)),
        fps_(options.images_fps) {
    if (files_.empty()) {
      ThrowBadInput("no image files (png, jpg, tif, bmp) in the folder",
                    ErrorLocation(input.path.string()),
                    "give a folder of images, read in name order");
    }
    ReadFirst();
  }

 protected:
  std::optional<StreamFrame> Read(std::int64_t index) override {
    if (index >= static_cast<std::int64_t>(files_.size())) return std::nullopt;
    StreamFrame frame;
    frame.index = index;
    frame.name = files_[static_cast<std::size_t>(index)].string();
    frame.bgr = ReadImage(frame.name, ImageColour::kBgr);
    frame.captured = Clock::now();
    frame.t = static_cast<double>(index) / fps_;
    if (frame.bgr.empty()) {
      ThrowBadInput("cannot decode the image", ErrorLocation(frame.name),
                    "the stream goes on with the next image");
    }
    return frame;
  }

 private:
  std::vector<std::filesystem::path> files_;
  double fps_;
};

}  // namespace

std::unique_ptr<FrameStream> OpenFrameStream(const FrameStreamInput& input,
                                             const FrameStreamOptions& options) {
  options.Check();
  std::unique_ptr<FrameStream> stream;
  if (input.kind == FrameStreamInput::Kind::kImages) {
    stream = std::make_unique<ImageFolderStream>(input, options);
  } else {
    stream = std::make_unique<CaptureStream>(input, options.max_frames);
  }
  if (options.prefetch) stream = PrefetchFrames(std::move(stream), options.prefetch_frames);
  return stream;
}

}  // namespace hoikit
