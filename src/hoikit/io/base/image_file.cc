#include "hoikit/io/base/image_file.h"

#include <spdlog/spdlog.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <system_error>

#include "hoikit/core/error.h"
#include "hoikit/io/base/image_decoders.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

bool StartsWith(const std::string& bytes, const char* signature, std::size_t n) {
  return bytes.size() >= n && bytes.compare(0, n, signature, n) == 0;
}

}  // namespace

void ApplyExifOrientation(int orientation, cv::Mat* image) {
  switch (orientation) {
    case 2:
      cv::flip(*image, *image, 1);
      break;
    case 3:
      cv::flip(*image, *image, -1);
      break;
    case 4:
      cv::flip(*image, *image, 0);
      break;
    case 5:
      cv::transpose(*image, *image);
      break;
    case 6:
      cv::transpose(*image, *image);
      cv::flip(*image, *image, 1);
      break;
    case 7:
      cv::transpose(*image, *image);
      cv::flip(*image, *image, -1);
      break;
    case 8:
      cv::transpose(*image, *image);
      cv::flip(*image, *image, 0);
      break;
    default:
      break;
  }
}

DecodedImage DecodeImageFile(const std::filesystem::path& path, ImageColour colour) {
  DecodedImage out;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.problem =
        std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return out;
  }
  std::string bytes;
  try {
    bytes = ReadWholeFile(path);
  } catch (const Error&) {
    out.problem = "cannot be read";
    return out;
  }
  if (bytes.empty()) {
    out.problem = "the file is empty";
    return out;
  }
  if (StartsWith(bytes, "\x89PNG\r\n\x1a\n", 8)) {
    DecodePng(bytes, colour, &out);
    return out;
  }
  if (StartsWith(bytes, "\xff\xd8\xff", 3) && DecodeJpeg(bytes, colour, &out)) return out;
  // Any other format (or a CMYK JPEG): OpenCV's decoders, as cv::imread reads them.
  const int flags =
      colour == ImageColour::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR;
  try {
    out.image = cv::imdecode(
        cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, bytes.data()), flags);
  } catch (const cv::Exception&) {
    out.image.release();
  }
  if (out.image.empty()) out.problem = "not an image file, or one OpenCV cannot decode";
  return out;
}

cv::Mat ReadImage(const std::filesystem::path& path, ImageColour colour) {
  DecodedImage decoded = DecodeImageFile(path, colour);
  if (decoded.image.empty()) return {};  // the caller names the file
  for (const std::string& warning : decoded.warnings) {
    spdlog::warn("{}: {}", path.string(), warning);
  }
  return decoded.image;
}

}  // namespace hoikit
