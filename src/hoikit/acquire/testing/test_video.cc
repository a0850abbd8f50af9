#include "hoikit/acquire/testing/test_video.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace hoikit::testing {

std::vector<cv::Mat> MovingPhotoFrames(const cv::Mat& photo, int count, cv::Size size) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < count; ++i) {
    const double step = i < count / 2 ? i : count - i;
    const double dx = 0.5 * (size.width - photo.cols) + 2.0 * step;
    const double dy = 0.5 * (size.height - photo.rows) + 1.0 * step;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat frame;
    cv::warpAffine(photo, frame, shift, size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    frames.push_back(frame);
  }
  return frames;
}

void WriteMjpgVideo(const std::filesystem::path& path, const std::vector<cv::Mat>& frames,
                    double fps) {
  if (frames.empty()) throw std::runtime_error("no frames for " + path.string());
  cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                         frames.front().size());
  if (!writer.isOpened()) throw std::runtime_error("cannot write " + path.string());
  for (const cv::Mat& f : frames) writer.write(f);
}

}  // namespace hoikit::testing
