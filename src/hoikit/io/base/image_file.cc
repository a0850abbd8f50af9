#include "hoikit/io/base/image_file.h"

#include <opencv2/imgcodecs.hpp>

namespace hoikit {

cv::Mat ReadImage(const std::filesystem::path& path, ImageColour colour) {
  const int flags = colour == ImageColour::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR;
  try {
    return cv::imread(path.string(), flags);
  } catch (const cv::Exception&) {
    return cv::Mat();
  }
}

}  // namespace hoikit
