#include "hoikit/io/hands/detection_drawing.h"

#include <opencv2/imgcodecs.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"

namespace hoikit {

void WriteDetectionDrawing(const std::filesystem::path& path, const cv::Mat& bgr) {
  if (path.has_parent_path()) CreateOutputFolder(path.parent_path());
  if (!cv::imwrite(path.string(), bgr)) {
    ThrowIo("cannot write drawing", ErrorLocation(path.string()));
  }
}

}  // namespace hoikit
