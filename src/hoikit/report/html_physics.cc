// The physics section (html_sections.h): forces and mass properties.
#include <cmath>
#include <map>

#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

const char* const kFingerColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};

std::string ForcesChart(const SessionReportData& d) {
  std::vector<LineSeries> series;
  for (std::size_t f = 0; f < d.forces->fingers.size(); ++f) {
    const std::string& finger = d.forces->fingers[f];
    const char* colour = kFingerColours[f % std::size(kFingerColours)];
    LineSeries& s = series.emplace_back(LineSeries{finger + " sensor", {}, {}, {}, colour});
    for (std::size_t row = 0; row < d.forces->steps.size(); ++row) {
      s.x.push_back(d.forces->steps[row].step);
      s.y.push_back(d.forces->Force(row, finger));
    }
    if (!d.true_contact_forces) continue;
    LineSeries& t = series.emplace_back(LineSeries{finger + " true normal", {}, {}, {},
                                                   colour, true});
    for (const ContactForceRow& r : *d.true_contact_forces) {
      if (r.finger != finger) continue;
      t.x.push_back(r.step);
      t.y.push_back(r.normal_n);
    }
  }
  return SvgLineChart("forces", "Fingertip forces per step (dashed: true normal force)",
                      series, "step", "N");
}

std::vector<std::string> MassCells(const std::string& name, const MassProperties& m) {
  const Eigen::Vector3d com_mm = m.com_in_object * 1000.0;
  return {HtmlEscape(name),          HtmlNumber(m.mass_kg * 1000.0), HtmlNumber(com_mm.x()),
          HtmlNumber(com_mm.y()),    HtmlNumber(com_mm.z()),
          HtmlNumber(m.inertia_about_com(0, 0) * 1e6), HtmlNumber(m.inertia_about_com(1, 1) * 1e6),
          HtmlNumber(m.inertia_about_com(2, 2) * 1e6)};
}

}  // namespace

std::string PhysicsSection(const SessionReportData& d) {
  const std::string title = "Forces and mass properties";
  if (!d.forces && !d.mass && !d.true_mass) {
    return HtmlAbsentSection("physics", title, d.forces.absent + "; " + d.mass.absent);
  }
  std::string body;
  body += d.forces ? "<div class=\"charts\">" + ForcesChart(d) + "</div>\n"
                   : HtmlAbsentNote(d.forces.absent);
  HtmlTable t{"mass", "Mass properties (object frame)",
              {"source", "mass (g)", "com x (mm)", "com y (mm)", "com z (mm)",
               "Ixx (1e-6 kg m\u00b2)", "Iyy (1e-6 kg m\u00b2)", "Izz (1e-6 kg m\u00b2)"},
              {}};
  if (d.mass) t.rows.push_back(MassCells("object.yaml (hoikit mass)", d.mass->mass.total));
  if (d.true_mass) t.rows.push_back(MassCells("ground truth", *d.true_mass));
  body += t.Render();
  if (!d.mass) body += HtmlAbsentNote(d.mass.absent);
  return HtmlSection("physics", title, body);
}

}  // namespace hoikit
