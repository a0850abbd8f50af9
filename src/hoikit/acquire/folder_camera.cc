#include "hoikit/acquire/folder_camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/io/base/image_file.h"

namespace hoikit {
namespace {

class FolderCamera final : public CameraSource {
 public:
  FolderCamera(std::string name, std::string description, FramePathFn path_of)
      : name_(std::move(name)), description_(std::move(description)),
        path_of_(std::move(path_of)) {}

  const std::string& Name() const override { return name_; }
  std::string Describe() const override { return description_; }

  cv::Mat Grab(const FrameRequest& request) override {
    const std::filesystem::path path = path_of_(request);
    if (path.empty()) {
      ThrowBadInput(fmt::format("the replayed folder has no image {} for this request",
                                request.index),
                    {description_, 0, name_});
    }
    cv::Mat image = ReadImage(path, ImageColour::kGray);
    if (image.empty()) {
      ThrowBadInput("missing or unreadable image", {path.string(), 0, name_});
    }
    return image;
  }

 private:
  std::string name_, description_;
  FramePathFn path_of_;
};

bool IsImageFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" ||
         ext == ".tiff" || ext == ".bmp";
}

}  // namespace

std::unique_ptr<CameraSource> MakeFolderCamera(std::string name, std::string description,
                                               FramePathFn path_of) {
  return std::make_unique<FolderCamera>(std::move(name), std::move(description),
                                        std::move(path_of));
}

std::vector<std::filesystem::path> ListImageFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> images;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && IsImageFile(entry.path())) images.push_back(entry.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

std::unique_ptr<CameraSource> MakeImageListCamera(std::string name,
                                                  const std::filesystem::path& dir) {
  const std::vector<std::filesystem::path> images = ListImageFiles(dir);
  if (images.empty()) {
    ThrowBadInput("no image files (png, jpg, tif, bmp) to replay", {dir.string(), 0, name},
                  "give a folder of images, one sub-folder per camera");
  }
  return MakeFolderCamera(
      name, fmt::format("folder {} ({} images)", dir.string(), images.size()),
      [images](const FrameRequest& request) -> std::filesystem::path {
        const auto i = static_cast<std::size_t>(request.index);
        return i < images.size() ? images[i] : std::filesystem::path();
      });
}

}  // namespace hoikit
