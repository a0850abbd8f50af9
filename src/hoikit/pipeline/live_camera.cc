#include "hoikit/pipeline/live_camera.h"

#include <fmt/format.h>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"

namespace hoikit {

Camera ReadLiveCamera(const std::filesystem::path& camera_yaml, cv::Size frames,
                      const std::string& source) {
  const Camera camera = ReadIntrinsicsYaml(camera_yaml).camera;
  if (camera.width == frames.width && camera.height == frames.height) return camera;
  ThrowBadInput(fmt::format("the camera model is for {}x{} images but the frames of {} "
                            "are {}x{}",
                            camera.width, camera.height, source, frames.width,
                            frames.height),
                ErrorLocation(camera_yaml.string(), 0, "image_width"),
                "give the intrinsics of the camera that recorded the frames");
}

Camera GuessLiveCamera(cv::Size frames) {
  const double f = frames.width;
  return Camera::Pinhole(CameraModel::kOpenCV, frames.width, frames.height, f, f,
                         0.5 * (frames.width - 1), 0.5 * (frames.height - 1));
}

}  // namespace hoikit
