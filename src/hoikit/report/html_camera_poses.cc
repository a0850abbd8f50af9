// The camera-poses section (html_sections.h).
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

// Table 6.2 per marker (results/marker_residuals.csv): a box plot of the markers' RMS
// by camera (seed 004 Fig. 6.4's form, one value per marker), per camera a bar per
// marker, and the table itself (collapsed).
std::string MarkerResidualsPart(const SessionReportData& d) {
  if (!d.marker_residuals) {
    return HtmlAbsentNote("residuals per marker: " + d.marker_residuals.absent);
  }
  HtmlTable t{"table-6-2-markers",
              "Table 6.2 per marker: reprojection error of each box marker (pixels)",
              {"camera", "marker", "observations", "rejected", "RMS", "max"},
              {}};
  std::vector<BoxGroup> groups;
  std::string bars;
  for (const std::string& name : d.Cameras()) {
    BoxGroup group{name, {}};
    std::vector<BarItem> items;
    for (const MarkerResidualsRow& row : *d.marker_residuals) {
      if (row.camera != name) continue;
      const MarkerResiduals& m = row.marker;
      t.rows.push_back({HtmlEscape(name), std::to_string(m.id),
                        std::to_string(m.observations), std::to_string(m.rejected),
                        HtmlNumber(m.rms_px), HtmlNumber(m.max_px)});
      if (m.observations == 0) continue;
      group.values.push_back(m.rms_px);
      items.push_back({std::to_string(m.id), m.rms_px});
    }
    if (items.empty()) continue;
    groups.push_back(std::move(group));
    bars +=
        SvgBarChart("marker-rms-" + name, name + ": RMS per box marker", items, "pixels");
  }
  if (groups.empty()) {
    return HtmlAbsentNote(
        "residuals per marker: " +
        MarkerResidualsCsvPath(SessionLayout(d.root).Results().dir).string() +
        " has no marker of the session's cameras");
  }
  return "<h3>Residuals per marker</h3><div class=\"charts\">" +
         SvgBoxPlot("marker-rms-box", "RMS per box marker by camera", groups, "pixels") +
         bars + "</div>\n<details><summary>The table per camera and marker (" +
         std::to_string(t.rows.size()) + " rows)</summary>" + t.Render() + "</details>\n";
}

}  // namespace

std::string CameraPosesSection(const SessionReportData& d) {
  const std::string title = "Camera poses";
  if (!d.rig) return HtmlAbsentSection("camera-poses", title, d.rig.absent);
  HtmlTable t{"table-6-2",
              "Table 6.2: camera poses from the box's markers (pixels, mm)",
              {"camera", "markers", "corners", "mean", "median", "std", "RMS", "max",
               "centre x", "centre y", "centre z"},
              {}};
  if (d.comparison) {
    for (const char* h :
         {"rotation err (deg)", "translation err (mm)", "centre err (mm)"})
      t.header.push_back(h);
  }
  for (const RigCamera& cam : d.rig->rig.cameras) {
    std::vector<std::string> row = {HtmlEscape(cam.name)};
    if (const auto it = d.rig->locate.find(cam.name); it != d.rig->locate.end()) {
      const ReprojectionStats& s = it->second;
      for (const std::string& cell :
           {std::to_string(s.num_markers), std::to_string(s.count), HtmlNumber(s.mean_px),
            HtmlNumber(s.median_px), HtmlNumber(s.std_px), HtmlNumber(s.rms_px),
            HtmlNumber(s.max_px)})
        row.push_back(cell);
    } else {
      row.insert(row.end(), 7, "\u2013");
    }
    const Eigen::Vector3d centre_mm = cam.cam_from_rig.Inverse().translation * 1000.0;
    for (int k = 0; k < 3; ++k) row.push_back(HtmlNumber(centre_mm[k], 1));
    if (d.comparison) {
      for (const CameraComparison& c : d.comparison->cameras) {
        if (c.name != cam.name || !c.has_pose) continue;
        row.push_back(HtmlNumber(c.pose.rot_err_deg, 4));
        row.push_back(HtmlNumber(c.pose.trans_err_mm));
        row.push_back(HtmlNumber(c.pose.center_err_mm));
      }
    }
    t.rows.push_back(std::move(row));
  }
  std::string body = t.Render();
  body += MarkerResidualsPart(d);
  std::vector<BoxGroup> groups;
  for (const std::string& name : d.Cameras()) {
    const CameraCorners& corners = d.corners.at(name);
    if (corners.marker_error_px.empty()) continue;
    BoxGroup& g = groups.emplace_back(BoxGroup{name, {}});
    for (const Eigen::Vector2d& e : corners.marker_error_px) g.values.push_back(e.norm());
  }
  body += groups.empty() ? HtmlAbsentNote(
                               "marker corners against the truth: the session has no "
                               "ground-truth or detected capture corners")
                         : "<div class=\"charts\">" +
                               SvgBoxPlot("marker-detect-error",
                                          "Capture marker corners: detected - "
                                          "true distance by camera",
                                          groups, "pixels") +
                               "</div>\n";
  return HtmlSection("camera-poses", title, body);
}

}  // namespace hoikit
