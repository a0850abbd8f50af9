// Videos for the tests and benchmarks of the live commands: frames made from a
// photograph (tests/data) moving slowly, as a hand or an object in a webcam stream,
// written as Motion-JPEG in an .avi container — the codec Debian's OpenCV writes and
// reads without FFmpeg's optional encoders (cv::VideoWriter with the MJPG FourCC).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace hoikit::testing {

// `count` frames of `size`: `photo` centred on a canvas of its edge colours (or
// cropped), shifted 2 px right and 1 px down per frame for the first half and back in
// the second, so a tracker follows it from frame to frame.
std::vector<cv::Mat> MovingPhotoFrames(const cv::Mat& photo, int count, cv::Size size);

// Writes `frames` (8-bit BGR, one size) as MJPG .avi at `fps` frames/s. Throws
// std::runtime_error when OpenCV cannot write it.
void WriteMjpgVideo(const std::filesystem::path& path, const std::vector<cv::Mat>& frames,
                    double fps = 30);

}  // namespace hoikit::testing
