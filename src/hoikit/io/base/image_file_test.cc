#include "hoikit/io/base/image_file.h"

#include <gtest/gtest.h>
#include <png.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;
using testing::ReadText;
using testing::WriteText;

// A textured 8-bit BGR test image: gradients, edges and noise, so that JPEG and the
// colour conversions have something to get wrong.
cv::Mat TestImage(int width = 97, int height = 61) {
  cv::Mat image(height, width, CV_8UC3);
  std::mt19937 rng(3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 255 / width),
                                            static_cast<uchar>(y * 255 / height),
                                            static_cast<uchar>(rng() % 256));
    }
  }
  cv::rectangle(image, cv::Rect(10, 10, 30, 20), cv::Scalar(20, 200, 90), cv::FILLED);
  return image;
}

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         (a.empty() || cv::norm(a, b, cv::NORM_INF) == 0.0);
}

// `bytes` with `chunk` (type and data; length and CRC added, the CRC broken when
// `bad_crc`) inserted after the PNG signature and IHDR.
std::string InsertPngChunk(const std::string& bytes, const std::string& type,
                           const std::string& data, std::uint32_t crc) {
  std::string chunk;
  const std::uint32_t n = static_cast<std::uint32_t>(data.size());
  for (int s = 24; s >= 0; s -= 8) chunk += static_cast<char>((n >> s) & 0xff);
  chunk += type + data;
  for (int s = 24; s >= 0; s -= 8) chunk += static_cast<char>((crc >> s) & 0xff);
  return bytes.substr(0, 33) + chunk + bytes.substr(33);
}

class ImageFileTest : public ::testing::Test {
 protected:
  // A 37x23 PNG written with libpng itself: `colour_type` at `bit_depth`, optionally
  // interlaced; samples from a fixed pattern (a 16-entry palette for
  // PNG_COLOR_TYPE_PALETTE).
  fs::path WriteWithLibpng(const std::string& name, int colour_type, int bit_depth,
                           bool interlaced) {
    const fs::path path = temp_ / name;
    const int width = 37, height = 23;
    FILE* file = std::fopen(path.string().c_str(), "wb");
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, file);
    png_set_IHDR(png, info, width, height, bit_depth, colour_type,
                 interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    std::vector<png_color> palette(16);
    for (int i = 0; i < 16; ++i) {
      palette[i] = {static_cast<png_byte>(i * 16), static_cast<png_byte>(255 - i * 9),
                    static_cast<png_byte>(i * i)};
    }
    if (colour_type == PNG_COLOR_TYPE_PALETTE)
      png_set_PLTE(png, info, palette.data(), 16);
    png_write_info(png, info);
    const int samples = colour_type == PNG_COLOR_TYPE_RGB ? 3 : 1;
    const int max = (1 << bit_depth) - 1;
    std::vector<std::vector<png_byte>> rows(height);
    std::vector<png_bytep> pointers;
    for (int y = 0; y < height; ++y) {
      // Pack samples of bit_depth bits, most significant first.
      rows[y].assign((width * samples * bit_depth + 7) / 8, 0);
      for (int i = 0; i < width * samples; ++i) {
        const int value = (i * 7 + y * 3) % (max + 1);
        const int bit = i * bit_depth;
        rows[y][bit / 8] |= static_cast<png_byte>(value << (8 - bit_depth - bit % 8));
      }
      pointers.push_back(rows[y].data());
    }
    png_write_image(png, pointers.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return path;
  }

  fs::path Write(const std::string& name, const cv::Mat& image,
                 const std::vector<int>& params = {}) {
    const fs::path path = temp_ / name;
    EXPECT_TRUE(cv::imwrite(path.string(), image, params)) << path;
    return path;
  }
  // ReadImage with stderr captured: what hoikit's callers get, and what reached stderr.
  cv::Mat ReadCapturingStderr(const fs::path& path, ImageColour colour,
                              std::string* err) {
    ::testing::internal::CaptureStderr();
    cv::Mat image = ReadImage(path, colour);
    *err = ::testing::internal::GetCapturedStderr();
    return image;
  }
  const testing::TempDir temp_;
};

// The pixels are cv::imread's, for every layout OpenCV itself writes.
TEST_F(ImageFileTest, DecodesAsCvImread) {
  const cv::Mat bgr = TestImage();
  cv::Mat gray, bgra, gray16, bgr16;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  gray.convertTo(gray16, CV_16U, 257.0);
  bgr.convertTo(bgr16, CV_16U, 250.0);
  std::vector<fs::path> files = {
      Write("bgr.png", bgr),
      Write("gray.png", gray),
      Write("bgra.png", bgra),
      Write("gray16.png", gray16),
      Write("bgr16.png", bgr16),
      Write("bgr.jpg", bgr, {cv::IMWRITE_JPEG_QUALITY, 80}),
      Write("gray.jpg", gray),
      Write("progressive.jpg", bgr, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}),
      Write("bgr.bmp", bgr)};
  // A PNG named .jpg is read as what it is.
  fs::copy_file(files[0], temp_ / "png_named.jpg");
  files.push_back(temp_ / "png_named.jpg");
  // Layouts OpenCV does not write: a 4-bit palette, Adam7 interlacing, 2-bit grey.
  files.push_back(WriteWithLibpng("palette.png", PNG_COLOR_TYPE_PALETTE, 4, false));
  files.push_back(WriteWithLibpng("interlaced.png", PNG_COLOR_TYPE_RGB, 8, true));
  files.push_back(WriteWithLibpng("gray2.png", PNG_COLOR_TYPE_GRAY, 2, false));
  for (const char* sample : {"left01.jpg", "baboon.jpg", "cards.png", "box.png"}) {
    const fs::path path = fs::path("/usr/share/doc/opencv-doc/examples/data") / sample;
    if (fs::exists(path)) files.push_back(path);
  }
  for (const fs::path& file : files) {
    for (const auto& [colour, flags] :
         {std::pair{ImageColour::kGray, cv::IMREAD_GRAYSCALE},
          std::pair{ImageColour::kBgr, cv::IMREAD_COLOR}}) {
      SCOPED_TRACE(file.string() + (colour == ImageColour::kGray ? " gray" : " bgr"));
      const DecodedImage decoded = DecodeImageFile(file, colour);
      EXPECT_EQ(decoded.problem, "");
      EXPECT_TRUE(decoded.warnings.empty());
      EXPECT_TRUE(SamePixels(decoded.image, cv::imread(file.string(), flags)));
    }
  }
}

// An Exif orientation of 6 (rotate 90 degrees clockwise to show) is applied.
TEST_F(ImageFileTest, AppliesTheJpegExifOrientation) {
  std::vector<uchar> encoded;
  cv::imencode(".jpg", TestImage(), encoded);
  std::string jpeg(encoded.begin(), encoded.end());
  // APP1: "Exif\0\0", a little-endian TIFF header, IFD0 with one entry:
  // orientation (0x0112), SHORT, 1 value, 6.
  const std::string tiff(
      "II*\0\x08\0\0\0\x01\0\x12\x01\x03\0\x01\0\0\0\x06\0\0\0\0\0\0\0", 26);
  const std::string payload = std::string("Exif\0\0", 6) + tiff;
  const std::size_t length = payload.size() + 2;
  const std::string app1 = std::string("\xff\xe1", 2) + static_cast<char>(length >> 8) +
                           static_cast<char>(length & 0xff) + payload;
  jpeg.insert(2, app1);
  WriteText(temp_ / "rotated.jpg", jpeg);
  const DecodedImage decoded = DecodeImageFile(temp_ / "rotated.jpg", ImageColour::kBgr);
  ASSERT_EQ(decoded.problem, "");
  EXPECT_EQ(decoded.image.rows, 97);
  EXPECT_EQ(decoded.image.cols, 61);
  EXPECT_TRUE(SamePixels(decoded.image,
                         cv::imread((temp_ / "rotated.jpg").string(), cv::IMREAD_COLOR)));
}

// libjpeg's "Premature end of JPEG file" is the file's warning, not a line on stderr.
TEST_F(ImageFileTest, TruncatedJpegWarnsThroughHoikitNotStderr) {
  const std::string jpeg = ReadText(Write("whole.jpg", TestImage(320, 240)));
  WriteText(temp_ / "cut.jpg", jpeg.substr(0, jpeg.size() / 2));
  const DecodedImage decoded = DecodeImageFile(temp_ / "cut.jpg", ImageColour::kGray);
  EXPECT_EQ(decoded.problem, "");
  EXPECT_EQ(decoded.image.size(), cv::Size(320, 240));
  EXPECT_TRUE(std::any_of(
      decoded.warnings.begin(), decoded.warnings.end(),
      [](const std::string& w) { return w.find("Premature end of JPEG file") == 0; }))
      << ::testing::PrintToString(decoded.warnings);

  std::ostringstream logged;
  auto logger = std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_mt>(logged));
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(logger);
  std::string err;
  const cv::Mat image = ReadCapturingStderr(temp_ / "cut.jpg", ImageColour::kGray, &err);
  spdlog::set_default_logger(previous);
  EXPECT_FALSE(image.empty());
  EXPECT_EQ(err, "");
  EXPECT_NE(
      logged.str().find((temp_ / "cut.jpg").string() + ": Premature end of JPEG file"),
      std::string::npos)
      << logged.str();
}

// Damaged metadata chunks (a tEXt with a wrong CRC, an iCCP profile too short) make
// libpng warn on stderr through cv::imread; the pixels are whole, so nothing is said.
TEST_F(ImageFileTest, PngMetadataWarningsAreDropped) {
  const cv::Mat bgr = TestImage();
  const std::string png = ReadText(Write("clean.png", bgr));
  std::string damaged =
      InsertPngChunk(png, "tEXt", std::string("Comment\0hi", 10), 0xdeadbeef);
  damaged = InsertPngChunk(damaged, "iCCP", std::string("p\0\0xx", 5), 0x12345678);
  WriteText(temp_ / "damaged.png", damaged);
  const DecodedImage decoded = DecodeImageFile(temp_ / "damaged.png", ImageColour::kBgr);
  EXPECT_EQ(decoded.problem, "");
  EXPECT_TRUE(decoded.warnings.empty());
  EXPECT_TRUE(SamePixels(decoded.image, bgr));
  std::string err;
  EXPECT_FALSE(
      ReadCapturingStderr(temp_ / "damaged.png", ImageColour::kBgr, &err).empty());
  EXPECT_EQ(err, "");
}

TEST_F(ImageFileTest, UndecodableFilesSayWhyAndStayOffStderr) {
  const std::string png = ReadText(Write("clean.png", TestImage()));
  WriteText(temp_ / "cut.png", png.substr(0, png.size() / 2));
  WriteText(temp_ / "empty.png", "");
  WriteText(temp_ / "text.jpg", "not an image");
  const std::string jpeg = ReadText(Write("clean.jpg", TestImage()));
  WriteText(temp_ / "header_only.jpg", jpeg.substr(0, 20));
  const struct {
    const char* file;
    const char* problem;
  } cases[] = {{"cut.png", "truncated"},
               {"empty.png", "empty"},
               {"text.jpg", "not an image"},
               {"header_only.jpg", "JPEG: "},
               {"missing.png", "no such file"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const DecodedImage decoded = DecodeImageFile(temp_ / c.file, ImageColour::kGray);
    EXPECT_TRUE(decoded.image.empty());
    EXPECT_NE(decoded.problem.find(c.problem), std::string::npos) << decoded.problem;
    std::string err;
    EXPECT_TRUE(ReadCapturingStderr(temp_ / c.file, ImageColour::kGray, &err).empty());
    EXPECT_EQ(err, "");
  }
}

}  // namespace
}  // namespace hoikit
