// Drawings of hand detections for a person to check (`hoikit hands detect --draw`):
// the image with the hands drawn on it (detect/draw_hands.h), one PNG per frame,
// encoded by OpenCV with its default PNG settings.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace hoikit {

// Writes `bgr` (8-bit BGR) to `path`, creating its folder. Throws Error(kIo) naming the
// path when it cannot be written.
void WriteDetectionDrawing(const std::filesystem::path& path, const cv::Mat& bgr);

}  // namespace hoikit
