#include "hoikit/pipeline/handover_live_depth.h"

#include "hoikit/io/handover/depth_png.h"

namespace hoikit {

std::filesystem::path LiveDepthPath(const std::filesystem::path& dir,
                                    const StreamFrame& frame) {
  if (!frame.name.empty()) {
    return dir / (std::filesystem::path(frame.name).stem().string() + ".png");
  }
  return DepthFramePath(dir, frame.index);
}

}  // namespace hoikit
