#include "hoikit/io/handover/depth_png.h"

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string_view>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {

std::filesystem::path DepthFramePath(const std::filesystem::path& dir, std::int64_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(frame));
  return dir / name;
}

namespace {

std::string TypeName(const cv::Mat& image) {
  const int depth = image.depth();
  const char* bits = depth == CV_8U    ? "8-bit"
                     : depth == CV_16U ? "16-bit"
                     : depth == CV_16S ? "16-bit signed"
                     : depth == CV_32F ? "32-bit float"
                                       : "unusual";
  return std::string(bits) + " with " + std::to_string(image.channels()) + " channel" +
         (image.channels() == 1 ? "" : "s");
}

}  // namespace

DepthImage ReadDepthPng(const std::filesystem::path& path, int width, int height) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ThrowIo("no such depth frame", {path.string()}, "check the depth folder");
  }
  const std::string bytes = ReadWholeFile(path, "cannot read the depth frame");
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U,
                                 const_cast<char*>(bytes.data())),
                         cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) ThrowBadInput("not a readable PNG", {path.string()});
  if (image.type() != CV_16UC1) {
    ThrowBadInput("depth must be a 16-bit single-channel PNG in millimetres, this is " +
                      TypeName(image),
                  {path.string(), 0, "type"},
                  "save the aligned depth stream as 16-bit PNG (mm)");
  }
  if (image.cols != width || image.rows != height) {
    ThrowBadInput("depth is " + std::to_string(image.cols) + "x" +
                      std::to_string(image.rows) + ", the colour image " +
                      std::to_string(width) + "x" + std::to_string(height),
                  {path.string(), 0, "size"},
                  "depth must be aligned to the colour image (one depth per pixel)");
  }
  DepthImage depth(width, height);
  for (int y = 0; y < height; ++y) {
    const std::uint16_t* row = image.ptr<std::uint16_t>(y);
    std::copy(row, row + width, depth.millimetres.begin() + static_cast<std::size_t>(y) * width);
  }
  return depth;
}

std::size_t WriteDepthPng(const std::filesystem::path& path, const DepthImage& depth) {
  const cv::Mat image(depth.height, depth.width, CV_16UC1,
                      const_cast<std::uint16_t*>(depth.millimetres.data()));
  std::vector<uchar> png;
  cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 6});
  WriteFileAtomic(path,
                  std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  return png.size();
}

}  // namespace hoikit
