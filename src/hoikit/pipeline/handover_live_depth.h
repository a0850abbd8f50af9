// Which aligned depth image goes with a live frame of `hoikit handover --video | --images
// | --camera ... --depth DIR` (16-bit PNG in millimetres, io/handover/depth_png.h):
//  - an image folder: the depth PNG of the same file stem, DIR/<stem>.png (colour
//    frames/000042.jpg or frames/cup_a.png -> DIR/000042.png, DIR/cup_a.png), so an image
//    the folder skips (undecodable) does not shift the pairing;
//  - a video or a camera: frame i of the stream (from 0) -> DIR/NNNNNN.png, i zero-padded
//    to 6 digits, the session's naming (DepthFramePath).
#pragma once

#include <filesystem>

#include "hoikit/acquire/frame_stream.h"

namespace hoikit {

std::filesystem::path LiveDepthPath(const std::filesystem::path& dir,
                                    const StreamFrame& frame);

}  // namespace hoikit
