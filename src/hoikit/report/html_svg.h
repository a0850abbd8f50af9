// Charts of the HTML report as inline SVG, written here so that a page needs no
// plotting library and a test can count what a chart holds. Every chart is
// <svg class="chart" data-chart="ID" data-marks="N">, N the number of drawn marks
// (bars, points, line vertices, cells, boxes) with class "mark"; the page's own check
// (web/report/report.js) asserts each rendered with its N marks. Values are in the
// units the caller's axis labels state.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoikit {

// Histogram of `values` in `bins` equal bins from 0 (or the minimum when negative) to
// the maximum.
std::string SvgHistogram(const std::string& id, const std::string& title,
                         const std::vector<double>& values, int bins,
                         const std::string& x_label);

// Box plots side by side: per group the median, quartiles and the 1.5 IQR whiskers.
struct BoxGroup {
  std::string name;
  std::vector<double> values;
};
std::string SvgBoxPlot(const std::string& id, const std::string& title,
                       const std::vector<BoxGroup>& groups, const std::string& y_label);

// One bar per named value, e.g. an error per keypoint or a fraction per camera.
struct BarItem {
  std::string name;
  double value = 0.0;
};
std::string SvgBarChart(const std::string& id, const std::string& title,
                        const std::vector<BarItem>& bars, const std::string& y_label);

// Lines over x; `band` (when not empty, one per point) draws y +- band shaded, e.g.
// a pose's 1-sigma around its error.
struct LineSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> band;
  std::string colour = "#1f77b4";
  bool dashed = false;
};
std::string SvgLineChart(const std::string& id, const std::string& title,
                         const std::vector<LineSeries>& series, const std::string& x_label,
                         const std::string& y_label);

// Points in equal-aspect axes with 1-sigma ellipses (semi-axes and the major axis'
// angle from x towards y, radians), seed 004 Figs. 6.5 and 6.7.
struct ScatterSet {
  std::string name;
  std::vector<Eigen::Vector2d> points;
  std::string colour = "#1f77b4";
};
struct SvgEllipse {
  std::string name;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double major = 0.0, minor = 0.0, angle_rad = 0.0;
  std::string colour = "#d62728";
};
std::string SvgScatter(const std::string& id, const std::string& title,
                       const std::vector<ScatterSet>& sets,
                       const std::vector<SvgEllipse>& ellipses, const std::string& x_label,
                       const std::string& y_label);

// A grid of counts over an image (row 0 at the top), drawn with the image's aspect:
// empty cells white, the fullest darkest. `counts` is rows x cols.
std::string SvgHeatmap(const std::string& id, const std::string& title,
                       const std::vector<std::vector<int>>& counts, double aspect);

// A grid of values over an image (row 0 at the top, rows x cols, `valid` the same
// shape), drawn with the image's aspect in a perceptually ordered colour scale (viridis,
// 0 dark violet to the largest value yellow) with a colour bar labelled `unit`. Cells
// that are not valid are light grey; every cell is a mark. Each cell's value is its
// tooltip; the chart carries data-max, the largest valid value as HtmlNumber writes it.
std::string SvgValueHeatmap(const std::string& id, const std::string& title,
                            const std::vector<std::vector<double>>& values,
                            const std::vector<std::vector<bool>>& valid, double aspect,
                            const std::string& unit);

}  // namespace hoikit
