#include "hoikit/io/base/png_file.h"

#include <opencv2/imgcodecs.hpp>
#include <string_view>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {

std::size_t WritePng(const std::filesystem::path& path, const cv::Mat& image,
                     int compression) {
  std::vector<uchar> png;
  cv::imencode(".png", image, png,
               {cv::IMWRITE_PNG_COMPRESSION, compression, cv::IMWRITE_PNG_STRATEGY,
                cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY});
  WriteFileAtomic(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  return png.size();
}

cv::Mat ReadPng(const std::filesystem::path& path) {
  RequireInputFile(path);
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) ThrowBadInput("not a readable image", {path.string()});
  return image;
}

}  // namespace hoikit
