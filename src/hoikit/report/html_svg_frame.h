// The frame every chart of html_svg.h is drawn in, shared by its files (html_svg.cc,
// html_svg_heatmap.cc): the SVG's size and plot margins (SVG user units, 1 = 1 CSS px),
// round axis ticks, and the chart's opening and closing tags with its data-chart and
// data-marks attributes. Internal to report/.
#pragma once

#include <string>
#include <vector>

namespace hoikit::svg_frame {

inline constexpr double kWidth = 440, kHeight = 270;
inline constexpr double kLeft = 56, kRight = 12, kTop = 26, kBottom = 40;

// Round tick values covering [lo, hi], about five of them.
std::vector<double> Ticks(double lo, double hi);
std::string TickLabel(double v);
// <figure><svg class="chart" data-chart=ID data-marks=MARKS ...> with the title.
std::string Open(const std::string& id, const std::string& title, int marks);
std::string Close();

}  // namespace hoikit::svg_frame
