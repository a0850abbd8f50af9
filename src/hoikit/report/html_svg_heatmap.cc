// The heat maps of html_svg.h: counts per cell (the corners' coverage) and values per
// cell with a colour bar (the projection's 1-sigma over the image).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_svg_frame.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

using svg_frame::Close;
using svg_frame::kBottom;
using svg_frame::kHeight;
using svg_frame::kLeft;
using svg_frame::kRight;
using svg_frame::kTop;
using svg_frame::kWidth;
using svg_frame::Open;
using svg_frame::TickLabel;
using svg_frame::Ticks;

}  // namespace

std::string SvgHeatmap(const std::string& id, const std::string& title,
                       const std::vector<std::vector<int>>& counts, double aspect) {
  const std::size_t rows = counts.size(), cols = rows ? counts[0].size() : 0;
  int top = 1;
  for (const auto& row : counts) {
    for (const int n : row) top = std::max(top, n);
  }
  const double h = kHeight - kTop - kBottom,
               w = std::min(kWidth - kLeft - kRight, h * aspect);
  const double ch = h / std::max<std::size_t>(rows, 1),
               cw = w / std::max<std::size_t>(cols, 1);
  std::string out = Open(id, title, static_cast<int>(rows * cols));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const int n = counts[r][c];
      const int shade = 255 - static_cast<int>(std::lround(200.0 * n / top));
      out += fmt::format(
          "<rect class=\"mark cell\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
          "height=\"{:.1f}\" fill=\"rgb({},{},255)\"><title>{}</title></rect>",
          kLeft + cw * c, kTop + ch * r, cw, ch, shade, shade, n);
    }
  }
  out += fmt::format(
      "<rect class=\"frame\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
      "height=\"{:.1f}\"/>",
      kLeft, kTop, w, h);
  return out + Close();
}

namespace {

// Viridis at five stops (matplotlib's), interpolated linearly; t in [0, 1].
std::string Viridis(double t) {
  static constexpr double kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double x = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(x), 3);
  const double f = x - i;
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    rgb[k] = static_cast<int>(
        std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  }
  return fmt::format("rgb({},{},{})", rgb[0], rgb[1], rgb[2]);
}

}  // namespace

std::string SvgValueHeatmap(const std::string& id, const std::string& title,
                            const std::vector<std::vector<double>>& values,
                            const std::vector<std::vector<bool>>& valid, double aspect,
                            const std::string& unit) {
  const std::size_t rows = values.size(), cols = rows ? values[0].size() : 0;
  double top = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      if (valid[r][c] && std::isfinite(values[r][c])) top = std::max(top, values[r][c]);
    }
  }
  const double scale = top > 0.0 ? top : 1.0;
  constexpr double kBarRoom = 62;  // the colour bar and its labels, right of the map
  double h = kHeight - kTop - kBottom, w = kWidth - kLeft - kRight - kBarRoom;
  if (h * aspect < w)
    w = h * aspect;
  else
    h = w / aspect;
  const double ch = h / std::max<std::size_t>(rows, 1),
               cw = w / std::max<std::size_t>(cols, 1);
  std::string out = Open(id, title, static_cast<int>(rows * cols));
  out.insert(out.find(" viewBox="), fmt::format(" data-max=\"{}\"", HtmlNumber(top)));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const bool ok = valid[r][c] && std::isfinite(values[r][c]);
      const std::string colour = ok ? Viridis(values[r][c] / scale) : "#ddd";
      // Stroked in its own colour, so that anti-aliasing leaves no seams between cells.
      out += fmt::format(
          "<rect class=\"mark cell\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.2f}\" "
          "height=\"{:.2f}\" fill=\"{}\" stroke=\"{}\" "
          "stroke-width=\"0.6\"><title>{}</title>"
          "</rect>",
          kLeft + cw * c, kTop + ch * r, cw, ch, colour, colour,
          ok ? HtmlNumber(values[r][c]) + " " + HtmlEscape(unit) : std::string("no ray"));
    }
  }
  out += fmt::format(
      "<rect class=\"frame\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
      "height=\"{:.1f}\"/>",
      kLeft, kTop, w, h);
  // The colour bar: 0 at the bottom, the largest value at the top.
  const double bar_x = kLeft + w + 14, bar_h = kHeight - kTop - kBottom;
  constexpr int kBarSteps = 32;
  out += "<g class=\"colour-bar\">";
  for (int i = 0; i < kBarSteps; ++i) {
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.2f}\" width=\"12\" height=\"{:.2f}\" "
        "fill=\"{}\"/>",
        bar_x, kTop + bar_h * (kBarSteps - 1 - i) / kBarSteps, bar_h / kBarSteps + 0.3,
        Viridis((i + 0.5) / kBarSteps));
  }
  out += fmt::format(
      "<rect class=\"frame\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" "
      "height=\"{:.1f}\"/>",
      bar_x, kTop, bar_h);
  for (const double t : Ticks(0.0, scale)) {
    const double y = kTop + bar_h * (1.0 - t / scale);
    out += fmt::format("<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>",
                       bar_x + 15, y + 3, TickLabel(t));
  }
  out += fmt::format(
      "<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" "
      "text-anchor=\"middle\">{}</text></g>",
      bar_x + 6, kHeight - kBottom + 16, HtmlEscape(unit));
  return out + Close();
}

}  // namespace hoikit
