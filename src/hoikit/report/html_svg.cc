#include "hoikit/report/html_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hoikit/core/median.h"
#include "hoikit/report/html_svg_frame.h"
#include "hoikit/report/html_text.h"

namespace hoikit {

namespace svg_frame {

std::vector<double> Ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (const double f : {1.0, 2.0, 5.0, 10.0}) {
    step = f * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string TickLabel(double v) { return fmt::format("{:g}", v); }

std::string Open(const std::string& id, const std::string& title, int marks) {
  return fmt::format(
      "<figure><svg class=\"chart\" data-chart=\"{}\" data-marks=\"{}\" viewBox=\"0 0 {} "
      "{}\" width=\"{}\" height=\"{}\" role=\"img\"><title>{}</title>"
      "<text class=\"chart-title\" x=\"{}\" y=\"16\">{}</text>",
      HtmlEscape(id), marks, kWidth, kHeight, kWidth, kHeight, HtmlEscape(title), kLeft,
      HtmlEscape(title));
}

std::string Close() { return "</svg></figure>\n"; }

}  // namespace svg_frame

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

// Maps data ranges onto the plot area; a degenerate range is widened.
struct Axes {
  double x0, x1, y0, y1;
  Axes(double xa, double xb, double ya, double yb) : x0(xa), x1(xb), y0(ya), y1(yb) {
    if (!(x1 > x0)) x1 = x0 + 1.0;
    if (!(y1 > y0)) y1 = y0 + 1.0;
  }
  double X(double x) const {
    return kLeft + (x - x0) / (x1 - x0) * (kWidth - kLeft - kRight);
  }
  double Y(double y) const {
    return kHeight - kBottom - (y - y0) / (y1 - y0) * (kHeight - kTop - kBottom);
  }
};

// The frame, ticks and labels of `axes`.
// Without x ticks for a box plot, whose x positions are its groups' names.
std::string Frame(const Axes& a, const std::string& x_label, const std::string& y_label,
                  bool x_ticks = true) {
  std::string out = fmt::format(
      "<rect class=\"frame\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
      "height=\"{:.1f}\"/>",
      kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  for (const double t : x_ticks ? Ticks(a.x0, a.x1) : std::vector<double>{}) {
    out += fmt::format(
        "<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" "
        "text-anchor=\"middle\">{}</text>",
        a.X(t), kHeight - kBottom + 14, TickLabel(t));
  }
  for (const double t : Ticks(a.y0, a.y1)) {
    out += fmt::format(
        "<line class=\"grid\" x1=\"{:.1f}\" x2=\"{:.1f}\" y1=\"{:.1f}\" "
        "y2=\"{:.1f}\"/><text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" "
        "text-anchor=\"end\">{}</text>",
        kLeft, kWidth - kRight, a.Y(t), a.Y(t), kLeft - 4, a.Y(t) + 4, TickLabel(t));
  }
  out += fmt::format(
      "<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" "
      "text-anchor=\"middle\">{}</text>",
      (kLeft + kWidth - kRight) / 2, kHeight - 6, HtmlEscape(x_label));
  out += fmt::format(
      "<text class=\"label\" transform=\"translate(14 {:.1f}) rotate(-90)\" "
      "text-anchor=\"middle\">{}</text>",
      (kTop + kHeight - kBottom) / 2, HtmlEscape(y_label));
  return out;
}

std::string Legend(const std::vector<std::pair<std::string, std::string>>& items) {
  std::string out;
  double y = kTop + 12;
  for (const auto& [name, colour] : items) {
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" "
        "fill=\"{}\"/><text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>",
        kWidth - kRight - 120, y - 9, colour, kWidth - kRight - 106, y, HtmlEscape(name));
    y += 14;
  }
  return out;
}

double Quantile(std::vector<double> sorted, double q) {
  std::sort(sorted.begin(), sorted.end());
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (pos - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

std::string SvgHistogram(const std::string& id, const std::string& title,
                         const std::vector<double>& values, int bins,
                         const std::string& x_label) {
  double lo = 0.0, hi = 1.0;
  if (!values.empty()) {
    lo = std::min(0.0, *std::min_element(values.begin(), values.end()));
    hi = *std::max_element(values.begin(), values.end());
  }
  if (!(hi > lo)) hi = lo + 1.0;
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (const double v : values) {
    const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
    ++counts[static_cast<std::size_t>(b)];
  }
  const int top = std::max(1, *std::max_element(counts.begin(), counts.end()));
  const Axes a(lo, hi, 0.0, top * 1.05);
  std::string out = Open(id, title, bins) + Frame(a, x_label, "count");
  for (int b = 0; b < bins; ++b) {
    const double x0 = lo + (hi - lo) * b / bins, x1 = lo + (hi - lo) * (b + 1) / bins;
    const int n = counts[static_cast<std::size_t>(b)];
    out += fmt::format(
        "<rect class=\"mark bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
        "height=\"{:.1f}\"><title>{}</title></rect>",
        a.X(x0), a.Y(n), std::max(0.5, a.X(x1) - a.X(x0) - 1), a.Y(0) - a.Y(n), n);
  }
  return out + Close();
}

std::string SvgBoxPlot(const std::string& id, const std::string& title,
                       const std::vector<BoxGroup>& groups, const std::string& y_label) {
  double hi = 0.0;  // the highest whisker: outliers are not drawn
  for (const BoxGroup& g : groups) {
    if (g.values.empty()) continue;
    const double q1 = Quantile(g.values, 0.25), q3 = Quantile(g.values, 0.75);
    for (const double v : g.values) {
      if (v <= q3 + 1.5 * (q3 - q1)) hi = std::max(hi, v);
    }
  }
  const Axes a(-0.5, static_cast<double>(groups.size()) - 0.5, 0.0, hi * 1.05);
  std::string out =
      Open(id, title, static_cast<int>(groups.size())) + Frame(a, "", y_label, false);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const BoxGroup& g = groups[i];
    const double x = a.X(static_cast<double>(i));
    out += fmt::format(
        "<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">"
        "{}</text>",
        x, kHeight - kBottom + 26, HtmlEscape(g.name));
    if (g.values.empty()) continue;
    const double q1 = Quantile(g.values, 0.25), q3 = Quantile(g.values, 0.75);
    const double med = Median(g.values);
    const double lo_fence = q1 - 1.5 * (q3 - q1), hi_fence = q3 + 1.5 * (q3 - q1);
    double lo = q3, top = q1;
    for (const double v : g.values) {
      if (v >= lo_fence) lo = std::min(lo, v);
      if (v <= hi_fence) top = std::max(top, v);
    }
    out += fmt::format(
        "<g class=\"mark box\"><line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
        "y2=\"{2:.1f}\"/><rect x=\"{3:.1f}\" y=\"{4:.1f}\" width=\"24\" "
        "height=\"{5:.1f}\"/>"
        "<line class=\"median\" x1=\"{3:.1f}\" x2=\"{6:.1f}\" y1=\"{7:.1f}\" "
        "y2=\"{7:.1f}\"/>"
        "<title>{8}: median {9:.3f}</title></g>",
        x, a.Y(lo), a.Y(top), x - 12, a.Y(q3), std::max(0.5, a.Y(q1) - a.Y(q3)), x + 12,
        a.Y(med), HtmlEscape(g.name), med);
  }
  return out + Close();
}

std::string SvgBarChart(const std::string& id, const std::string& title,
                        const std::vector<BarItem>& bars, const std::string& y_label) {
  double hi = 0.0;
  for (const BarItem& b : bars) hi = std::max(hi, b.value);
  const Axes a(-0.5, static_cast<double>(bars.size()) - 0.5, 0.0, hi * 1.05);
  std::string out =
      Open(id, title, static_cast<int>(bars.size())) + Frame(a, "", y_label, false);
  const double width = std::max(1.0, a.X(1.0) - a.X(0.0) - 2.0);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double x = a.X(static_cast<double>(i)), v = std::max(0.0, bars[i].value);
    out += fmt::format(
        "<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">"
        "{}</text>",
        x, kHeight - kBottom + 14, HtmlEscape(bars[i].name));
    out += fmt::format(
        "<rect class=\"mark bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
        "height=\"{:.1f}\"><title>{}: {:.3f}</title></rect>",
        x - width / 2, a.Y(v), width, std::max(0.5, a.Y(0) - a.Y(v)),
        HtmlEscape(bars[i].name), bars[i].value);
  }
  return out + Close();
}

std::string SvgLineChart(const std::string& id, const std::string& title,
                         const std::vector<LineSeries>& series,
                         const std::string& x_label, const std::string& y_label) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = 0.0, y1 = -INFINITY;
  int marks = 0;
  for (const LineSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double band = s.band.empty() ? 0.0 : s.band[i];
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i] - band);
      y1 = std::max(y1, s.y[i] + band);
    }
    marks += static_cast<int>(s.x.size());
  }
  if (!std::isfinite(x0)) x0 = 0.0, x1 = 1.0, y1 = 1.0;
  const Axes a(x0, x1, y0, y1 * 1.05);
  std::string out = Open(id, title, marks) + Frame(a, x_label, y_label);
  std::vector<std::pair<std::string, std::string>> legend;
  for (const LineSeries& s : series) {
    if (!s.band.empty() && !s.x.empty()) {
      std::string band = "M";
      for (std::size_t i = 0; i < s.x.size(); ++i)
        band += fmt::format("{:.1f},{:.1f} ", a.X(s.x[i]), a.Y(s.y[i] + s.band[i]));
      for (std::size_t i = s.x.size(); i-- > 0;)
        band += fmt::format("{:.1f},{:.1f} ", a.X(s.x[i]), a.Y(s.y[i] - s.band[i]));
      out += "<path class=\"band\" fill=\"" + s.colour + "\" d=\"" + band + "Z\"/>";
    }
    std::string points;
    for (std::size_t i = 0; i < s.x.size(); ++i)
      points += fmt::format("{:.1f},{:.1f} ", a.X(s.x[i]), a.Y(s.y[i]));
    out += fmt::format("<polyline class=\"line\" stroke=\"{}\"{} points=\"{}\"/>",
                       s.colour, s.dashed ? " stroke-dasharray=\"5 3\"" : "", points);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      out += fmt::format(
          "<circle class=\"mark\" fill=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" "
          "r=\"2.5\"><title>{} {:g}: {:.4g}</title></circle>",
          s.colour, a.X(s.x[i]), a.Y(s.y[i]), HtmlEscape(s.name), s.x[i], s.y[i]);
    }
    legend.emplace_back(s.name, s.colour);
  }
  return out + Legend(legend) + Close();
}

std::string SvgScatter(const std::string& id, const std::string& title,
                       const std::vector<ScatterSet>& sets,
                       const std::vector<SvgEllipse>& ellipses,
                       const std::string& x_label, const std::string& y_label) {
  // Half-height of the view, the same scale on both axes: three times the largest
  // ellipse (a few far outliers would shrink the ellipses to dots), else the points'.
  double r = 0.0;
  for (const SvgEllipse& e : ellipses)
    r = std::max(r, e.centre.cwiseAbs().maxCoeff() + 3.0 * e.major);
  if (r == 0.0) {
    for (const ScatterSet& s : sets) {
      for (const Eigen::Vector2d& p : s.points) r = std::max(r, p.cwiseAbs().maxCoeff());
    }
  }
  r = r > 0.0 ? r * 1.05 : 1.0;
  // Equal aspect: the x range is widened to the plot area's shape.
  const double aspect = (kWidth - kLeft - kRight) / (kHeight - kTop - kBottom);
  const Axes a(-r * aspect, r * aspect, -r, r);
  int marks = static_cast<int>(ellipses.size());
  int outside = 0;  // points beyond the view, left out
  std::string marks_svg;
  for (const ScatterSet& s : sets) {
    for (const Eigen::Vector2d& p : s.points) {
      if (std::abs(p.x()) > r * aspect || std::abs(p.y()) > r) {
        ++outside;
        continue;
      }
      ++marks;
      marks_svg += fmt::format(
          "<circle class=\"mark\" fill=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" "
          "r=\"1.6\"/>",
          s.colour, a.X(p.x()), a.Y(p.y()));
    }
  }
  std::string out = Open(id, title, marks) + Frame(a, x_label, y_label) + marks_svg;
  if (outside > 0) {
    out += fmt::format(
        "<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\">{} points "
        "outside the view</text>",
        kLeft + 4, kHeight - kBottom - 4, outside);
  }
  std::vector<std::pair<std::string, std::string>> legend;
  for (const ScatterSet& s : sets) legend.emplace_back(s.name, s.colour);
  const double px_per_unit = a.X(1.0) - a.X(0.0);
  for (const SvgEllipse& e : ellipses) {
    // The plot's y points up and SVG's down: an angle from x towards +y in the data is
    // a negative (anticlockwise) SVG rotation.
    out += fmt::format(
        "<ellipse class=\"mark ellipse\" stroke=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" "
        "rx=\"{:.2f}\" ry=\"{:.2f}\" transform=\"rotate({:.2f} {:.1f} {:.1f})\">"
        "<title>{}</title></ellipse>",
        e.colour, a.X(e.centre.x()), a.Y(e.centre.y()), e.major * px_per_unit,
        e.minor * px_per_unit, -e.angle_rad * 180.0 / M_PI, a.X(e.centre.x()),
        a.Y(e.centre.y()), HtmlEscape(e.name));
    legend.emplace_back(e.name, e.colour);
  }
  return out + Legend(legend) + Close();
}

}  // namespace hoikit
