// The calibration section (html_sections.h).
#include <algorithm>
#include <cmath>

#include "hoikit/calib/projection_uncertainty.h"
#include "hoikit/core/error.h"
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

constexpr int kGridCols = 16, kGridRows = 9;  // coverage cells over the image

const CameraComparison* FindComparison(const SessionReportData& d,
                                       const std::string& name) {
  if (!d.comparison) return nullptr;
  for (const CameraComparison& c : d.comparison->cameras) {
    if (c.name == name && c.has_intrinsics) return &c;
  }
  return nullptr;
}

std::string Table61(const SessionReportData& d) {
  HtmlTable t{"table-6-1",
              "Table 6.1: intrinsic calibration per camera (pixels)",
              {"camera", "views used", "rejected", "corners", "mean", "median", "std",
               "RMS", "max", "coverage %", "fx", "fy", "cx", "cy"},
              {}};
  const bool truth = d.comparison.value.has_value();
  if (truth) {
    for (const char* h : {"fx rel. err", "cx err", "cy err", "distortion max err",
                          "detected vs true RMS"})
      t.header.push_back(h);
  }
  for (const std::string& name : d.Cameras()) {
    const ReportPart<Intrinsics>& part = d.intrinsics.at(name);
    if (!part) {
      t.rows.push_back({HtmlEscape(name),
                        "<span class=\"absent\">" + HtmlEscape(part.absent) + "</span>"});
      continue;
    }
    const Camera& cam = part->camera;
    std::vector<std::string> row = {HtmlEscape(name)};
    if (part->stats) {
      const CalibrationStats& s = *part->stats;
      const ReprojectionStats& r = s.reprojection;
      for (const std::string& cell :
           {std::to_string(s.views_used), std::to_string(s.views_rejected),
            std::to_string(r.count), HtmlNumber(r.mean_px), HtmlNumber(r.median_px),
            HtmlNumber(r.std_px), HtmlNumber(r.rms_px), HtmlNumber(r.max_px),
            s.coverage >= 0 ? HtmlNumber(100.0 * s.coverage, 1) : std::string("\u2013")})
        row.push_back(cell);
    } else {
      row.insert(row.end(), 9, "\u2013");
    }
    for (const double v : {cam.fx(), cam.fy(), cam.cx(), cam.cy()})
      row.push_back(HtmlNumber(v, 2));
    if (const CameraComparison* c = FindComparison(d, name)) {
      row.push_back(HtmlNumber(c->intrinsics.fx_rel_err, 6));
      row.push_back(HtmlNumber(c->intrinsics.cx_err_px));
      row.push_back(HtmlNumber(c->intrinsics.cy_err_px));
      row.push_back(HtmlNumber(c->intrinsics.dist_max_px));
      row.push_back(c->calib_detect_rms_px >= 0 ? HtmlNumber(c->calib_detect_rms_px)
                                                : std::string("\u2013"));
    }
    t.rows.push_back(std::move(row));
  }
  return t.Render();
}

std::vector<std::vector<int>> CoverageGrid(const std::vector<Eigen::Vector2d>& corners,
                                           int width, int height) {
  std::vector<std::vector<int>> grid(kGridRows, std::vector<int>(kGridCols, 0));
  for (const Eigen::Vector2d& p : corners) {
    const int c =
        std::clamp(static_cast<int>(p.x() / width * kGridCols), 0, kGridCols - 1);
    const int r =
        std::clamp(static_cast<int>(p.y() / height * kGridRows), 0, kGridRows - 1);
    ++grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  }
  return grid;
}

std::vector<double> Norms(const std::vector<Eigen::Vector2d>& errors) {
  std::vector<double> out;
  out.reserve(errors.size());
  for (const Eigen::Vector2d& e : errors) out.push_back(e.norm());
  return out;
}

// Cells across the image of the projection's 1-sigma map; rows keep them square.
constexpr int kSigmaColumns = 32;

constexpr const char* kSigmaExplanation =
    "<p>For each cell, the ray through the cell's centre (back-projected with the "
    "estimated intrinsics) is projected again, and its pixel covariance J &Sigma; "
    "J<sup>T</sup> follows to first order from the covariance &Sigma; of the intrinsics "
    "(J = &part;&pi;/&part;&theta;, exact derivatives; calib/projection_uncertainty.h). "
    "Drawn: the 1&sigma; ellipse's semi-major axis, the square root of the covariance's "
    "largest eigenvalue, in pixels. Grey cells have no ray (the distortion is not "
    "invertible there).</p>\n";

// The projection's 1-sigma over each camera's image, or why a camera has none.
std::string ProjectionSigmaMaps(const SessionReportData& d,
                                const std::vector<std::string>& cameras) {
  std::string charts, notes;
  for (const std::string& name : cameras) {
    const ReportPart<Intrinsics>& part = d.intrinsics.at(name);
    if (!part) continue;
    const Camera& camera = part->camera;
    if (part->params_covariance.size() == 0) {
      notes +=
          HtmlAbsentNote(name + ": the intrinsics' covariance is absent (" +
                         SessionLayout(d.root).Results().Intrinsics(name).string() +
                         " has no parameter_covariance; `hoikit calibrate` writes it)");
      continue;
    }
    ProjectionSigmaOptions options;
    options.columns = kSigmaColumns;
    options.rows = std::max(
        1, static_cast<int>(std::lround(
               kSigmaColumns * static_cast<double>(camera.height) / camera.width)));
    options.measure = PixelSigmaMeasure::kLargestAxis;
    try {
      const ProjectionSigmaMap map =
          MapProjectionSigma(camera, part->params_covariance, options);
      std::vector<std::vector<double>> values(map.rows);
      std::vector<std::vector<bool>> valid(map.rows);
      for (int r = 0; r < map.rows; ++r) {
        for (int c = 0; c < map.columns; ++c) {
          values[r].push_back(map.At(r, c));
          valid[r].push_back(map.valid[r * map.columns + c]);
        }
      }
      charts += SvgValueHeatmap(
          "projection-sigma-" + name,
          name + ": 1\u03c3 of the projection (max " + HtmlNumber(map.max_px) + " px)",
          values, valid, static_cast<double>(camera.width) / camera.height, "px");
    } catch (const Error& e) {
      notes += HtmlAbsentNote(name + ": " + e.message());
    }
  }
  std::string out = "<h3>Projection uncertainty over the image</h3>";
  out += kSigmaExplanation;
  if (!charts.empty()) out += "<div class=\"charts\">" + charts + "</div>\n";
  return out + notes;
}

}  // namespace

std::string CalibrationSection(const SessionReportData& d) {
  const std::string title = "Calibration";
  const std::vector<std::string> cameras = d.Cameras();
  const bool any = std::any_of(cameras.begin(), cameras.end(), [&](const std::string& c) {
    return d.intrinsics.at(c).value.has_value();
  });
  if (!any) {
    return HtmlAbsentSection(
        "calibration", title,
        cameras.empty() ? d.spec.absent : d.intrinsics.at(cameras[0]).absent);
  }
  std::string body = Table61(d);
  std::string coverage, errors;
  std::vector<BoxGroup> view_rms;
  std::vector<double> all_view_rms;
  for (const std::string& name : cameras) {
    const ReportPart<Intrinsics>& part = d.intrinsics.at(name);
    if (!part) continue;
    const CameraCorners& corners = d.corners.at(name);
    coverage += SvgHeatmap(
        "coverage-" + name, name + ": detected chessboard corners per cell",
        CoverageGrid(corners.calib_detected, part->camera.width, part->camera.height),
        static_cast<double>(part->camera.width) / part->camera.height);
    if (!corners.calib_error_px.empty()) {
      errors += SvgHistogram("calib-detect-error-" + name,
                             name + ": detected - true corner distance",
                             Norms(corners.calib_error_px), 30, "pixels");
    }
    BoxGroup& g = view_rms.emplace_back(BoxGroup{name, {}});
    if (part->stats) {
      for (const CalibrationView& v : part->stats->views) {
        if (!v.used) continue;
        g.values.push_back(v.rms_px);
        all_view_rms.push_back(v.rms_px);
      }
    }
  }
  body += "<h3>Residuals per view</h3><div class=\"charts\">" +
          SvgHistogram("calib-view-rms", "RMS reprojection error per view, all cameras",
                       all_view_rms, 20, "pixels") +
          SvgBoxPlot("calib-view-rms-box", "RMS per view by camera", view_rms, "pixels") +
          "</div>\n";
  body += "<h3>Corner coverage of each image</h3><div class=\"charts\">" + coverage +
          "</div>\n";
  body += ProjectionSigmaMaps(d, cameras);
  body += errors.empty() ? HtmlAbsentNote(
                               "detected corners against the truth: the "
                               "session has no ground-truth corners")
                         : "<h3>Detected corners against the truth</h3><div "
                           "class=\"charts\">" +
                               errors + "</div>\n";
  return HtmlSection("calibration", title, body);
}

}  // namespace hoikit
