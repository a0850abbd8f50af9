#include "frame_source_options.h"

namespace hoikit::cli {

FrameStreamInput ChooseFrameSource(const std::string& video, const std::string& images,
                                   int camera) {
  if (!video.empty()) return {FrameStreamInput::Kind::kVideo, video};
  if (!images.empty()) return {FrameStreamInput::Kind::kImages, images};
  return {FrameStreamInput::Kind::kCamera, {}, camera};
}

}  // namespace hoikit::cli
