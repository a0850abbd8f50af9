// Reading an image file (PNG, JPEG, … : whatever OpenCV's decoders read). Every image
// hoikit reads goes through here, so a corrupt or truncated file is one case: an empty
// cv::Mat, which the caller reports with the file's name and skips.
//
// PNG and JPEG files (recognised by their first bytes, whatever the extension) are
// decoded here with libpng and libjpeg, the libraries OpenCV decodes them with, and
// the same conversions as cv::imread (grey = 0.299 R + 0.587 G + 0.114 B for PNG, the
// JPEG's luma for JPEG; 16-bit samples keep their high byte; alpha dropped; a JPEG's
// Exif orientation applied), so the pixels are cv::imread's. The point of decoding
// them here: the libraries' own messages ("libpng warning: iCCP: known incorrect
// sRGB profile", "Premature end of JPEG file", "Corrupt JPEG data: 12 extraneous
// bytes") would otherwise go straight to stderr, unattributed. Here they are
// collected per file: a message about the pixels (a truncated or corrupt JPEG, a PNG
// whose image data is damaged) is a warning of that file; one about a PNG's ancillary
// metadata chunks (lower-case first letter: iCCP, tEXt, pHYs, ...), which never
// change the pixels, is dropped. Other formats (TIFF, BMP, ...) and CMYK JPEGs go to
// OpenCV's decoders (cv::imdecode) as they are; OpenCV keeps their libraries'
// messages to itself. Not applied: the orientation of a PNG's eXIf chunk.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace hoikit {

enum class ImageColour {
  kGray,  // 8-bit, one channel
  kBgr,   // 8-bit, three channels in OpenCV's order
};

// What decoding one file gave.
struct DecodedImage {
  cv::Mat image;        // empty when the file could not be decoded
  std::string problem;  // why not, e.g. "not an image file" (empty when decoded)
  // The decoder's complaints about the pixels of an image it still decoded, e.g.
  // "Premature end of JPEG file (the rest of the image is grey)".
  std::vector<std::string> warnings;
};

// Never throws for a bad file (missing, unreadable, truncated, not an image): that is
// `problem`.
DecodedImage DecodeImageFile(const std::filesystem::path& path, ImageColour colour);

// The image at `path` converted to `colour`, or an empty cv::Mat when the file is
// missing, unreadable or cannot be decoded. The warnings of a decoded image are
// logged (spdlog, warning level) as "FILE: warning", the file's path first.
cv::Mat ReadImage(const std::filesystem::path& path, ImageColour colour);

}  // namespace hoikit
