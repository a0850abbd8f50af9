// The simulators' image files: 8-bit PNG, written atomically, and read back as they
// were written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <opencv2/core.hpp>

namespace hoikit {

// Encodes `image` as PNG with zlib level `compression` (0-9) and the Huffman-only
// strategy: sensor noise leaves LZ77 nothing to match, so it is both faster (~35 vs
// 46 ms per 1920x1080 image) and ~15 % smaller than the default strategy. Returns the
// bytes written.
std::size_t WritePng(const std::filesystem::path& path, const cv::Mat& image,
                     int compression);

// The image in `path` as stored (IMREAD_UNCHANGED: the simulators' greyscale images
// come back as CV_8UC1). A missing file or one that does not decode is
// Error(kBadInput) naming it; an unreadable one Error(kIo) (core/input_file.h).
cv::Mat ReadPng(const std::filesystem::path& path);

}  // namespace hoikit
