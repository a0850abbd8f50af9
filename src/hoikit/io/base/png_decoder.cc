// PNG through libpng, with cv::imread's transformations (imgcodecs' PNG decoder): the
// palette and low bit depths expanded, 16-bit samples cut to their high byte, alpha
// dropped, grey from colour with the 0.299 / 0.587 / 0.114 weights, BGR order.
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "hoikit/io/base/image_decoders.h"

namespace hoikit {
namespace {

struct PngReader {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  std::vector<std::string>* warnings = nullptr;
  char problem[256] = {};
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* reader = static_cast<PngReader*>(png_get_error_ptr(png));
  std::snprintf(reader->problem, sizeof(reader->problem), "%s", message);
  png_longjmp(png, 1);
}

// "iCCP: known incorrect sRGB profile": libpng names the chunk first; an ancillary
// chunk (lower-case first letter) holds metadata, never pixels.
bool IsAncillaryChunkMessage(const char* message) {
  if (std::strlen(message) < 5 || message[4] != ':') return false;
  for (int i = 0; i < 4; ++i) {
    if (!std::isalpha(static_cast<unsigned char>(message[i]))) return false;
  }
  return std::islower(static_cast<unsigned char>(message[0])) != 0;
}

void OnPngWarning(png_structp png, png_const_charp message) {
  if (IsAncillaryChunkMessage(message)) return;
  auto* reader = static_cast<PngReader*>(png_get_error_ptr(png));
  std::vector<std::string>& warnings = *reader->warnings;
  if (std::find(warnings.begin(), warnings.end(), message) == warnings.end()) {
    warnings.emplace_back(message);
  }
}

void ReadPngBytes(png_structp png, png_bytep out, png_size_t count) {
  auto* reader = static_cast<PngReader*>(png_get_io_ptr(png));
  if (reader->size - reader->pos < count) {
    png_error(png, "the file ends before the image does (truncated)");
  }
  std::memcpy(out, reader->data + reader->pos, count);
  reader->pos += count;
}

}  // namespace

void DecodePng(const std::string& bytes, ImageColour colour, DecodedImage* out) {
  PngReader reader;
  reader.data = reinterpret_cast<const unsigned char*>(bytes.data());
  reader.size = bytes.size();
  reader.warnings = &out->warnings;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, OnPngError, OnPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    out->problem = "PNG: out of memory";
    return;
  }
  // Set once every row is decoded: an error after that (a damaged chunk after the
  // image data, a missing end) leaves the image whole.
  volatile bool pixels_done = false;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (pixels_done) {
      out->warnings.push_back(std::string("after the image data: ") + reader.problem);
    } else {
      out->image.release();
      out->problem = std::string("PNG: ") + reader.problem;
    }
    return;
  }
  png_set_read_fn(png, &reader, ReadPngBytes);
  png_read_info(png, info);
  const int colour_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (bit_depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
  const bool has_colour = (colour_type & PNG_COLOR_MASK_COLOR) != 0;
  if (colour == ImageColour::kBgr) {
    if (has_colour) {
      png_set_bgr(png);
    } else {
      png_set_gray_to_rgb(png);
    }
  } else if (has_colour) {
    png_set_rgb_to_gray_fixed(png, PNG_ERROR_ACTION_NONE, 29900, 58700);
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int width = static_cast<int>(png_get_image_width(png, info));
  const int height = static_cast<int>(png_get_image_height(png, info));
  const int channels = colour == ImageColour::kGray ? 1 : 3;
  if (png_get_channels(png, info) != channels ||
      png_get_rowbytes(png, info) != static_cast<png_size_t>(width) * channels) {
    png_error(png, "unexpected sample layout");
  }
  if (static_cast<double>(width) * height * channels > kMaxDecodedImageBytes) {
    png_error(png, "the image is too large to decode (over 1 GiB of pixels)");
  }
  out->image.create(height, width, channels == 1 ? CV_8UC1 : CV_8UC3);
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < height; ++y) png_read_row(png, out->image.ptr(y), nullptr);
  }
  pixels_done = true;
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace hoikit
