// JPEG through libjpeg(-turbo), as cv::imread decodes it (imgcodecs' JPEG decoder):
// grey is the JPEG's own luma (JCS_GRAYSCALE), colour is decoded straight to BGR,
// and the Exif orientation of an APP1 segment is applied. libjpeg's warnings (data
// damaged but decoded on) are collected; its errors end the decoding (setjmp /
// longjmp, libjpeg's own way out of an error).
#include <algorithm>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

// After <cstddef> and <cstdio>: jpeglib.h uses size_t and FILE without including them.
// clang-format off
#include <jpeglib.h>
#include <jerror.h>  // JWRN_JPEG_EOF
// clang-format on

#include "hoikit/io/base/image_decoders.h"

namespace hoikit {
namespace {

struct JpegErrors {
  jpeg_error_mgr manager;  // first, so that cinfo->err casts to JpegErrors
  std::jmp_buf jump;
  std::vector<std::string>* warnings = nullptr;
  char problem[JMSG_LENGTH_MAX] = {};
};

void OnJpegError(j_common_ptr cinfo) {
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, errors->problem);
  std::longjmp(errors->jump, 1);
}

// libjpeg's messages: level -1 a warning (corrupt data, decoding goes on), >= 0 traces.
void OnJpegMessage(j_common_ptr cinfo, int level) {
  if (level >= 0) return;
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  char text[JMSG_LENGTH_MAX];
  (*cinfo->err->format_message)(cinfo, text);
  std::string warning = text;
  if (cinfo->err->msg_code == JWRN_JPEG_EOF) {
    warning += " (the file is truncated: the rest of the image is filled in grey)";
  }
  std::vector<std::string>& warnings = *errors->warnings;
  if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end()) {
    warnings.push_back(warning);
  }
  ++cinfo->err->num_warnings;
}

// The orientation tag (0x0112) of IFD0 in an APP1 "Exif" segment, or 1.
int ExifOrientation(const jpeg_saved_marker_ptr markers) {
  for (jpeg_saved_marker_ptr m = markers; m != nullptr; m = m->next) {
    const unsigned char* p = m->data;
    const std::size_t n = m->data_length;
    if (m->marker != JPEG_APP0 + 1 || n < 14 ||
        std::string(p, p + 6) != std::string("Exif\0\0", 6)) {
      continue;
    }
    const unsigned char* tiff = p + 6;
    const std::size_t size = n - 6;
    const bool little = tiff[0] == 'I' && tiff[1] == 'I';
    if (!little && !(tiff[0] == 'M' && tiff[1] == 'M')) continue;
    auto u16 = [&](std::size_t at) -> std::uint32_t {
      return little ? tiff[at] | tiff[at + 1] << 8 : tiff[at] << 8 | tiff[at + 1];
    };
    auto u32 = [&](std::size_t at) -> std::uint32_t {
      return little ? u16(at) | u16(at + 2) << 16 : u16(at) << 16 | u16(at + 2);
    };
    const std::size_t ifd = u32(4);
    if (ifd + 2 > size) continue;
    const std::size_t entries = u16(ifd);
    for (std::size_t e = 0; e < entries && ifd + 2 + 12 * (e + 1) <= size; ++e) {
      const std::size_t at = ifd + 2 + 12 * e;
      if (u16(at) == 0x0112 && u16(at + 2) == 3) return static_cast<int>(u16(at + 8));
    }
  }
  return 1;
}

}  // namespace

bool DecodeJpeg(const std::string& bytes, ImageColour colour, DecodedImage* out) {
  jpeg_decompress_struct cinfo;
  JpegErrors errors;
  errors.warnings = &out->warnings;
  cinfo.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = OnJpegError;
  errors.manager.emit_message = OnJpegMessage;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    out->image.release();
    out->problem = std::string("JPEG: ") + errors.problem;
    return true;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xffff);
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
    jpeg_destroy_decompress(&cinfo);
    out->warnings.clear();
    return false;
  }
  cinfo.out_color_space = colour == ImageColour::kGray ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  const int channels = colour == ImageColour::kGray ? 1 : 3;
  if (static_cast<double>(cinfo.output_width) * cinfo.output_height * channels >
      kMaxDecodedImageBytes) {
    std::snprintf(errors.problem, sizeof(errors.problem),
                  "the image is too large to decode (over 1 GiB of pixels)");
    std::longjmp(errors.jump, 1);
  }
  out->image.create(static_cast<int>(cinfo.output_height),
                    static_cast<int>(cinfo.output_width),
                    channels == 1 ? CV_8UC1 : CV_8UC3);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out->image.ptr(static_cast<int>(cinfo.output_scanline));
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  const int orientation = ExifOrientation(cinfo.marker_list);
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  ApplyExifOrientation(orientation, &out->image);
  return true;
}

}  // namespace hoikit
