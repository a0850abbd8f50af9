#include "hoikit/io/calibration/board_print.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cmath>
#include <string>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr double kMetresPerInch = 0.0254;

void AppendBigEndian(std::uint32_t value, std::string* out) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<char>(value >> shift));
}

// A pHYs chunk (PNG 1.2 §4.2.4.2): pixels per metre in x and y, unit byte 1 = metre.
std::string PhysChunk(std::uint32_t pixels_per_metre) {
  std::string body = "pHYs";
  AppendBigEndian(pixels_per_metre, &body);
  AppendBigEndian(pixels_per_metre, &body);
  body.push_back('\1');
  std::string chunk;
  AppendBigEndian(9, &chunk);
  chunk += body;
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(body.data()),
                          static_cast<uInt>(body.size()));
  AppendBigEndian(static_cast<std::uint32_t>(crc), &chunk);
  return chunk;
}

// A PDF literal string: ( ) and \ escaped, non-ASCII bytes as '?'.
std::string PdfString(const std::string& text) {
  std::string out = "(";
  for (const char c : text) {
    if (c == '(' || c == ')' || c == '\\') out.push_back('\\');
    out.push_back(static_cast<unsigned char>(c) < 0x80 ? c : '?');
  }
  return out + ")";
}

}  // namespace

void BoardPrintOptions::Check() const {
  HOIKIT_CHECK_OPTION(BoardPrintOptions, margin_m, std::isfinite(margin_m) && margin_m >= 0);
  HOIKIT_CHECK_OPTION(BoardPrintOptions, dpi, std::isfinite(dpi) && dpi >= 30 && dpi <= 2400);
}

void WriteBoardSvg(const std::filesystem::path& path, const BoardDrawing& drawing,
                   const BoardPrintOptions& options) {
  options.Check();
  const double mm = 1000.0;
  const double m = options.margin_m;
  const double caption_mm = options.caption.empty() ? 0.0 : 6.0;
  const double width = (drawing.width_m + 2 * m) * mm;
  const double height = (drawing.height_m + 2 * m) * mm + caption_mm;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.4f}mm\" height=\"{1:.4f}mm\" "
      "viewBox=\"0 0 {0:.4f} {1:.4f}\">\n"
      "<title>{2}</title>\n"
      "<rect x=\"0\" y=\"0\" width=\"{0:.4f}\" height=\"{1:.4f}\" fill=\"white\"/>\n"
      "<g fill=\"black\" shape-rendering=\"crispEdges\">\n",
      width, height, options.caption);
  for (const PrintedRect& r : drawing.black) {
    svg += fmt::format("<rect x=\"{:.4f}\" y=\"{:.4f}\" width=\"{:.4f}\" height=\"{:.4f}\"/>\n",
                       (r.x + m) * mm, (r.y + m) * mm, r.width * mm, r.height * mm);
  }
  svg += "</g>\n";
  if (!options.caption.empty()) {
    svg += fmt::format(
        "<text x=\"{:.4f}\" y=\"{:.4f}\" font-family=\"sans-serif\" font-size=\"3\" "
        "fill=\"black\">{} (print at 100 %)</text>\n",
        m * mm, height - 2.0, options.caption);
  }
  svg += "</svg>\n";
  WriteFileAtomic(path, svg);
}

void WriteBoardPdf(const std::filesystem::path& path, const BoardDrawing& drawing,
                   const BoardPrintOptions& options) {
  options.Check();
  const double pt = 72.0 / kMetresPerInch;  // points per metre
  const double m = options.margin_m;
  const double caption_m = options.caption.empty() ? 0.0 : 0.006;
  const double width = (drawing.width_m + 2 * m) * pt;
  const double height = (drawing.height_m + 2 * m + caption_m) * pt;
  // The page's top is the pattern's top margin; PDF's y grows upwards.
  std::string content = "0 g\n";
  for (const PrintedRect& r : drawing.black) {
    content += fmt::format("{:.4f} {:.4f} {:.4f} {:.4f} re\n", (r.x + m) * pt,
                           height - (r.y + m + r.height) * pt, r.width * pt, r.height * pt);
  }
  content += "f\n";
  if (!options.caption.empty()) {
    content += fmt::format("BT /F1 8.5 Tf {:.4f} {:.4f} Td {} Tj ET\n", m * pt, 0.002 * pt,
                           PdfString(options.caption + " (print at actual size, 100 %)"));
  }
  const std::vector<std::string> objects = {
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      fmt::format("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 {:.4f} {:.4f}] "
                  "/Contents 4 0 R /Resources << /Font << /F1 5 0 R >> >> >>",
                  width, height),
      fmt::format("<< /Length {} >>\nstream\n{}endstream", content.size(), content),
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>",
      fmt::format("<< /Title {} /Producer (hoikit board) >>", PdfString(options.caption))};
  std::string pdf = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";  // binary marker (PDF 1.4 §3.4.1)
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += fmt::format("{} 0 obj\n{}\nendobj\n", i + 1, objects[i]);
  }
  const std::size_t xref = pdf.size();
  pdf += fmt::format("xref\n0 {}\n0000000000 65535 f \n", objects.size() + 1);
  for (const std::size_t offset : offsets) pdf += fmt::format("{:010d} 00000 n \n", offset);
  pdf += fmt::format("trailer\n<< /Size {} /Root 1 0 R /Info {} 0 R >>\nstartxref\n{}\n%%EOF\n",
                     objects.size() + 1, objects.size(), xref);
  WriteFileAtomic(path, pdf);
}

cv::Mat RasteriseBoard(const BoardDrawing& drawing, const BoardPrintOptions& options) {
  options.Check();
  const double px_per_m = options.dpi / kMetresPerInch;
  const double m = options.margin_m;
  const int width = static_cast<int>(std::lround((drawing.width_m + 2 * m) * px_per_m));
  const int height = static_cast<int>(std::lround((drawing.height_m + 2 * m) * px_per_m));
  if (static_cast<double>(width) * height > 4e8) {
    ThrowUsage(fmt::format("the board would be a {}x{} px image", width, height),
               "lower --dpi");
  }
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(255));
  for (const PrintedRect& r : drawing.black) {
    // Pixel (i, j) covers [i, i+1) x [j, j+1) px; black when its centre is inside.
    const auto first = [&](double metres) {
      return static_cast<int>(std::ceil((metres + m) * px_per_m - 0.5));
    };
    const int x0 = std::max(0, first(r.x)), x1 = std::min(width, first(r.x + r.width));
    const int y0 = std::max(0, first(r.y)), y1 = std::min(height, first(r.y + r.height));
    if (x1 > x0 && y1 > y0) image(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(0);
  }
  return image;
}

cv::Size WriteBoardPng(const std::filesystem::path& path, const BoardDrawing& drawing,
                       const BoardPrintOptions& options) {
  const cv::Mat image = RasteriseBoard(drawing, options);
  std::vector<std::uint8_t> png;
  cv::imencode(".png", image, png);
  // The pHYs chunk goes after IHDR (8-byte signature + 25-byte IHDR chunk).
  std::string bytes(png.begin(), png.end());
  const auto ppm = static_cast<std::uint32_t>(std::lround(options.dpi / kMetresPerInch));
  bytes.insert(8 + 25, PhysChunk(ppm));
  WriteFileAtomic(path, bytes);
  return image.size();
}

}  // namespace hoikit
