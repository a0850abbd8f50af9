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
