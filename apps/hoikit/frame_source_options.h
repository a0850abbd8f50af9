// The live frame source of `hoikit touch` and `hoikit handover`, from their --video,
// --images and --camera options. Each command checks first that exactly one was given
// (their usage messages differ).
#pragma once

#include <string>

#include "hoikit/acquire/frame_stream.h"

namespace hoikit::cli {

// The video file when `video` is set, else the image folder when `images` is, else the
// camera with index `camera`.
FrameStreamInput ChooseFrameSource(const std::string& video, const std::string& images,
                                   int camera);

}  // namespace hoikit::cli
