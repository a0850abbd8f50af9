// Reading an image file (PNG, JPEG, … : whatever OpenCV's decoders read). Every image
// hoikit reads goes through here, so a corrupt or truncated file is one case: an empty
// cv::Mat, which the caller reports with the file's name and skips.
#pragma once

#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace hoikit {

enum class ImageColour {
  kGray,  // 8-bit, one channel
  kBgr,   // 8-bit, three channels in OpenCV's order
};

// The image at `path` converted to `colour`, or an empty cv::Mat when the file is
// missing, unreadable or cannot be decoded (OpenCV's exceptions on corrupt data are
// caught and read as "cannot be decoded").
cv::Mat ReadImage(const std::filesystem::path& path, ImageColour colour);

}  // namespace hoikit
