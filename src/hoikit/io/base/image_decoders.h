// The PNG and JPEG decoders behind image_file.h (internal to io/base): libpng and
// libjpeg with error handlers that collect the libraries' messages into a
// DecodedImage instead of stderr.
#pragma once

#include <string>

#include "hoikit/io/base/image_file.h"

namespace hoikit {

// The largest decoded image either decoder accepts, bytes (1 GiB): a header that claims
// more is refused before any allocation.
inline constexpr double kMaxDecodedImageBytes = 1024.0 * 1024.0 * 1024.0;

// `bytes` begins with the PNG signature. Fills out->image, or out->problem.
void DecodePng(const std::string& bytes, ImageColour colour, DecodedImage* out);

// `bytes` begins with a JPEG SOI marker. Fills out->image (Exif orientation applied)
// or out->problem and returns true; returns false, touching nothing, for a CMYK or
// YCCK JPEG, which is left to cv::imread.
bool DecodeJpeg(const std::string& bytes, ImageColour colour, DecodedImage* out);

// Flips and transposes `image` as the Exif orientation tag value (1-8; others: as is)
// says the stored pixels are to be shown, as cv::imread does.
void ApplyExifOrientation(int orientation, cv::Mat* image);

}  // namespace hoikit
