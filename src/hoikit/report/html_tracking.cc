// The tracking section (html_sections.h).
#include <algorithm>

#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"
#include "hoikit/tracking/error_direction.h"

namespace hoikit {
namespace {

// Points drawn per camera in the error-direction scatter; the ellipse uses them all.
constexpr std::size_t kMaxScatterPoints = 1500;
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                "#9467bd", "#8c564b", "#e377c2", "#17becf"};

const char* Colour(std::size_t i) { return kColours[i % std::size(kColours)]; }

std::vector<std::string> StatsCells(const ErrorTableRow& r) {
  return {HtmlEscape(r.camera),        std::to_string(r.num_markers),
          std::to_string(r.stats.count), HtmlNumber(r.stats.mean_px),
          HtmlNumber(r.stats.std_px),   HtmlNumber(r.stats.median_px),
          HtmlNumber(r.stats.rms_px),   HtmlNumber(r.stats.max_px)};
}

const std::vector<std::string> kStatsHeader = {"camera", "markers", "corners", "mean",
                                               "std",    "median",  "RMS",     "max"};

std::string ReprojectionTables(const TrackSummaryFigures& f) {
  std::string out;
  HtmlTable overall{"table-6-5", "Table 6.5: fingertips over every camera (pixels)",
                    kStatsHeader, {}};
  overall.header[0] = "fingertip";
  for (const BodyErrorTable& t : f.tables) {
    const bool object = t.body == "object";
    HtmlTable table{object ? "table-6-3" : "table-6-4-" + t.body,
                    object ? "Table 6.3: the object's markers per camera (pixels)"
                           : "Table 6.4: fingertip " + t.body + " per camera (pixels)",
                    kStatsHeader, {}};
    for (const ErrorTableRow& r : t.rows) table.rows.push_back(StatsCells(r));
    out += table.Render();
    if (!object && !t.rows.empty()) {
      std::vector<std::string> row = StatsCells(t.overall());
      row[0] = HtmlEscape(t.body);
      overall.rows.push_back(std::move(row));
    }
  }
  if (!overall.rows.empty()) out += overall.Render();
  return out;
}

std::string DirectionCharts(const SessionReportData& d) {
  std::vector<SvgEllipse> reprojection;
  for (std::size_t i = 0; i < d.track_summary->tables.size(); ++i) {
    const BodyErrorTable& t = d.track_summary->tables[i];
    if (t.direction.count < 2) continue;
    reprojection.push_back({t.body, t.direction.mean_px, t.direction.sigma_major_px,
                            t.direction.sigma_minor_px, t.direction.major_angle_rad,
                            Colour(i)});
  }
  std::string out = SvgScatter("track-error-ellipses",
                               "Reprojection error direction per body: bias and 1\u03c3",
                               {}, reprojection, "dx (px)", "dy (px)");
  std::vector<ScatterSet> sets;
  std::vector<SvgEllipse> ellipses;
  const std::vector<std::string> cameras = d.Cameras();
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const std::vector<Eigen::Vector2d>& errors = d.corners.at(cameras[i]).marker_error_px;
    if (errors.size() < 2) continue;
    ScatterSet& s = sets.emplace_back(ScatterSet{cameras[i], {}, Colour(i)});
    const std::size_t stride = errors.size() / kMaxScatterPoints + 1;
    for (std::size_t k = 0; k < errors.size(); k += stride) s.points.push_back(errors[k]);
    const ErrorDirection dir = ComputeErrorDirection(errors);
    ellipses.push_back({cameras[i] + " 1\u03c3", dir.mean_px, dir.sigma_major_px,
                        dir.sigma_minor_px, dir.major_angle_rad, Colour(i)});
  }
  if (!sets.empty()) {
    out += SvgScatter("marker-error-scatter",
                      "Marker corners: detected - true, with 1\u03c3 ellipses", sets,
                      ellipses, "dx (px)", "dy (px)");
  }
  return out;
}

LineSeries StepSeries(const std::string& name, const BodyTrackComparison& body,
                      bool rotation, const char* colour) {
  LineSeries s{name, {}, {}, {}, colour, false};
  bool sigma = true;
  for (const BodyTrackComparison::Step& step : body.steps) {
    s.x.push_back(step.step);
    s.y.push_back(rotation ? step.rot_err_deg : step.trans_err_mm);
    const double band = rotation ? step.rot_sigma_deg : step.trans_sigma_mm;
    sigma = sigma && band >= 0.0;
    s.band.push_back(std::max(0.0, band));
  }
  if (!sigma) s.band.clear();
  return s;
}

std::string TruthCharts(const TrackComparison& tc) {
  std::string out;
  for (const bool rotation : {true, false}) {
    std::vector<LineSeries> series = {StepSeries("object", tc.object, rotation, Colour(0))};
    std::size_t i = 1;
    for (const auto& [finger, body] : tc.fingertips)
      series.push_back(StepSeries(finger, body, rotation, Colour(i++)));
    out += SvgLineChart(rotation ? "track-rot-error" : "track-trans-error",
                        rotation ? "Rotation error against the truth per step (band: 1\u03c3)"
                                 : "Translation error against the truth per step (band: 1\u03c3)",
                        series, "step", rotation ? "degrees" : "mm");
  }
  HtmlTable t{"track-truth", "Poses against the truth (degrees, mm)",
              {"body", "steps tracked", "true steps", "multi-view", "rot max", "rot RMS",
               "trans max", "trans RMS", "contact max (mm)"},
              {}};
  auto add = [&](const std::string& name, const BodyTrackComparison& b) {
    t.rows.push_back({HtmlEscape(name), std::to_string(b.steps_tracked),
                      std::to_string(b.steps_total), std::to_string(b.steps_multiview),
                      HtmlNumber(b.rot_err_deg_max, 4), HtmlNumber(b.rot_err_deg_rms, 4),
                      HtmlNumber(b.trans_err_mm_max), HtmlNumber(b.trans_err_mm_rms),
                      b.contact_err_mm_max ? HtmlNumber(*b.contact_err_mm_max)
                                           : std::string("\u2013")});
  };
  add("object", tc.object);
  for (const auto& [finger, body] : tc.fingertips) add(finger, body);
  return t.Render() + "<div class=\"charts\">" + out + "</div>\n";
}

std::string RigidGraspTable(const TrackSummaryFigures& f) {
  HtmlTable t{"rigid-grasp", "Rigid grasp: deviations from one object_from_finger",
              {"finger", "rigid", "check ok", "steps used", "steps compared",
               "rot dev max (deg)", "rot dev RMS (deg)", "trans dev max (mm)",
               "trans dev RMS (mm)", "reprojection RMS (px)"},
              {}};
  for (const RigidGraspFigures& g : f.rigid_grasp) {
    t.rows.push_back({HtmlEscape(g.finger), g.rigid ? "yes" : "no", g.ok ? "yes" : "no",
                      std::to_string(g.steps_used), std::to_string(g.steps_compared),
                      HtmlNumber(g.rot_dev_deg_max), HtmlNumber(g.rot_dev_deg_rms),
                      HtmlNumber(g.trans_dev_mm_max), HtmlNumber(g.trans_dev_mm_rms),
                      HtmlNumber(g.reproj_rms_px)});
  }
  return t.Render();
}

}  // namespace

std::string TrackingSection(const SessionReportData& d) {
  const std::string title = "Tracking";
  if (!d.track_summary) return HtmlAbsentSection("tracking", title, d.track_summary.absent);
  std::string body = ReprojectionTables(*d.track_summary);
  body += "<h3>Error directions</h3><div class=\"charts\">" + DirectionCharts(d) +
          "</div>\n";
  body += "<h3>Against the ground truth</h3>";
  if (d.comparison && d.comparison->tracking.has_results) {
    body += TruthCharts(d.comparison->tracking);
  } else {
    body += HtmlAbsentNote(d.comparison ? "the session's tracked poses were not compared"
                                        : d.comparison.absent);
  }
  if (!d.track_summary->rigid_grasp.empty()) body += RigidGraspTable(*d.track_summary);
  if (d.contacts) {
    body += "<p>Contact points: " + std::to_string(d.contacts->size()) +
            " (step, finger) rows in results/contacts.csv, drawn in the 3D scene.</p>\n";
  } else {
    body += HtmlAbsentNote(d.contacts.absent);
  }
  return HtmlSection("tracking", title, body);
}

}  // namespace hoikit
