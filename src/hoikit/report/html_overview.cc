// The overview section (html_sections.h).
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_text.h"

namespace hoikit {

std::string OverviewSection(const SessionReportData& d) {
  std::string body;
  if (d.spec) {
    const SessionSpec& s = *d.spec;
    HtmlTable t{"session", "", {"", ""}, {}};
    t.rows = {{"folder", HtmlEscape(d.root.string())},
              {"description", HtmlEscape(s.description)},
              {"made by", HtmlEscape(s.source)},
              {"synthetic (ground truth)", s.synthetic ? "yes" : "no"},
              {"cameras", std::to_string(s.cameras.size())},
              {"image", std::to_string(s.image_width) + " \u00d7 " +
                            std::to_string(s.image_height) + " px"},
              {"calibration views per camera", std::to_string(s.calib_views)},
              {"steps", std::to_string(s.num_steps)}};
    body += t.Render();
  } else if (d.hands.rig || d.ranging) {
    // Not an acquisition-box session: a multi-view hands or a hands-mono folder.
    HtmlTable t{"session", "", {"", ""}, {}};
    t.rows.push_back({"folder", HtmlEscape(d.root.string())});
    if (d.hands.rig) {
      std::string names;
      for (const std::string& name : d.hands.rig->rig.Names())
        names += (names.empty() ? "" : ", ") + name;
      t.rows.push_back({"kind", "multi-view hands (rig.yaml, keypoints/)"});
      t.rows.push_back({"cameras", std::to_string(d.hands.rig->rig.cameras.size()) +
                                       ": " + HtmlEscape(names)});
      t.rows.push_back({"ground truth", d.hands.truth ? "yes" : "no"});
    } else {
      t.rows.push_back({"kind", "hands-mono (session.json), `hoikit range eval`"});
      t.rows.push_back(
          {"test frames", std::to_string(d.ranging->evaluation.test_frames)});
    }
    body += t.Render();
  } else {
    body += HtmlAbsentNote(d.spec.absent);
  }
  if (!d.problems.empty()) {
    body += "<div class=\"problems\"><h3>Files that could not be read</h3><ul>";
    for (const std::string& p : d.problems) body += "<li>" + HtmlEscape(p) + "</li>";
    body += "</ul></div>\n";
  }
  return HtmlSection("overview", "Session", body);
}

}  // namespace hoikit
