// A camera that replays image files, as if it took them: for testing an acquisition
// without cameras, or re-running one from the images of an earlier session.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hoikit/acquire/camera_source.h"

namespace hoikit {

// Where the image of each request is; an empty path means there is none.
using FramePathFn = std::function<std::filesystem::path(const FrameRequest&)>;

// Reads the file `path_of(request)` (any format OpenCV reads, as 8-bit grey). Throws
// Error(kBadInput) naming the file when it is missing or does not decode, or naming
// the camera when there is no file for the request.
std::unique_ptr<CameraSource> MakeFolderCamera(std::string name, std::string description,
                                               FramePathFn path_of);

// The images of `dir` (*.png, *.jpg, *.jpeg, *.tif, *.tiff, *.bmp) in name order:
// request index n (step, view or frame) returns the n-th image, whatever its kind. Throws Error(kBadInput) when `dir`
// holds no image.
std::unique_ptr<CameraSource> MakeImageListCamera(std::string name,
                                                  const std::filesystem::path& dir);

// The image files of `dir` (the extensions above, any case) in name order; empty when
// there are none or `dir` cannot be listed.
std::vector<std::filesystem::path> ListImageFiles(const std::filesystem::path& dir);

}  // namespace hoikit
