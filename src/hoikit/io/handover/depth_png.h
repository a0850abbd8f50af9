// Depth frames as 16-bit PNG files, one per colour frame, in millimetres, aligned to
// the colour image (the RealSense convention: what librealsense's align-to-colour
// gives and its viewer saves); 0 = no depth. A file named by the frame number,
// zero-padded to 6 digits: DIR/000012.png (docs/handover.md "Handover session").
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "hoikit/interaction/depth_image.h"

namespace hoikit {

// DIR/NNNNNN.png for `frame`.
std::filesystem::path DepthFramePath(const std::filesystem::path& dir, std::int64_t frame);

// Reads a depth PNG and checks it against the colour image's size. Errors
// (hoikit::Error) name the file: kIo when it is missing; kBadInput when it does not
// decode, is not 16-bit single-channel (field "type", e.g. an 8-bit greyscale or
// colour PNG saved by mistake), or is not `width` × `height` (field "size": depth
// not aligned to colour).
DepthImage ReadDepthPng(const std::filesystem::path& path, int width, int height);

// Writes atomically (PNG compression 6). Returns the bytes written.
std::size_t WriteDepthPng(const std::filesystem::path& path, const DepthImage& depth);

}  // namespace hoikit
