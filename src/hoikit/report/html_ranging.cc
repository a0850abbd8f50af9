// The ranging section (html_sections.h): `hoikit range eval`'s evaluation of a
// hands-mono session, seed 000's Tables 2-4 (measured distance per true distance and
// condition, MRE per row and column, Eq. 25) for every model, the limit's MRE, and MRE
// against the true distance as a chart.
#include <string>

#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

constexpr const char* kModels[6] = {"model1", "model2", "model3",
                                    "model4", "hoikit", "limit"};
constexpr const char* kTitles[6] = {
    "model1: similar-triangle ranging with pitch correction",
    "model2: SNN + triangular ranging",
    "model3: SNN + camera-pose ranging (seed 000 Eq. 7-14)",
    "model4: model3 + hand pose calibration + virtual-hand compensation (Eq. 15-24)",
    "hoikit: robust PnP of the calibrated palm, detector bias removed",
    "limit: Cram\u00e9r-Rao bound of the palm pose on hoikit's frames (expected MRE)"};
const char* const kModelColours[6] = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                 "#9467bd", "#d62728", "#555555"};

// One model's table: the mean measured distance (cm) per cell, or for the limit its
// expected relative error (%), with the MRE of each row and column.
std::string ModelTable(int m, const ModelErrors& e) {
  const bool measured = m < 5;
  HtmlTable t{
      std::string("ranging-") + kModels[m],
      std::string(kTitles[m]) + (measured ? " (mean measured cm; MRE %)" : " (%)"),
      {"real (cm)", "indoor", "outdoor", "no occlusion", "occlusion", "MRE (%)"},
      {}};
  for (const auto& [cm, cells] : e.by_cell) {
    std::vector<std::string> row = {std::to_string(cm)};
    for (const char* c : kConditionNames) {
      const auto it = cells.find(c);
      if (it == cells.end() || it->second.frames == 0)
        row.push_back("\u2013");
      else
        row.push_back(measured ? HtmlNumber(100.0 * it->second.MeanMeasured(), 2)
                               : HtmlPercent(it->second.Mre(), 2));
    }
    row.push_back(HtmlPercent(e.by_distance.at(cm).Mre(), 2));
    t.rows.push_back(std::move(row));
  }
  std::vector<std::string> total = {"MRE (%)"};
  for (const char* c : kConditionNames) {
    const auto it = e.by_condition.find(c);
    total.push_back(it == e.by_condition.end() ? "\u2013"
                                               : HtmlPercent(it->second.Mre(), 2));
  }
  total.push_back(HtmlPercent(e.all.Mre(), 2));
  t.rows.push_back(std::move(total));
  return t.Render() + "<p class=\"note\">" + std::to_string(e.all.frames) + " frames, " +
         std::to_string(e.all.missing) + " without a distance.</p>\n";
}

}  // namespace

std::string RangingSection(const SessionReportData& d) {
  const std::string title = "Ranging";
  if (!d.ranging) return HtmlAbsentSection("ranging", title, d.ranging.absent);
  const RangingEvaluation& eval = d.ranging->evaluation;
  std::string body = "<p><code>hoikit range eval</code> of this session: " +
                     std::to_string(eval.test_frames) + " test frames.</p>\n";
  std::vector<LineSeries> series;
  std::string tables;
  HtmlTable summary{"ranging-mre",
                    "MRE per model and condition (%), seed 000 Eq. 25",
                    {"model", "frames", "without", "indoor", "outdoor", "no occlusion",
                     "occlusion", "all"},
                    {}};
  for (int m = 0; m < 6; ++m) {
    const ModelErrors* e = eval.table.Find(kModels[m]);
    if (e == nullptr) continue;
    std::vector<std::string> row = {kModels[m], std::to_string(e->all.frames),
                                    std::to_string(e->all.missing)};
    for (const char* c : kConditionNames) {
      const auto it = e->by_condition.find(c);
      row.push_back(it == e->by_condition.end() ? "\u2013"
                                                : HtmlPercent(it->second.Mre(), 2));
    }
    row.push_back(HtmlPercent(e->all.Mre(), 2));
    summary.rows.push_back(std::move(row));
    LineSeries& s =
        series.emplace_back(LineSeries{kModels[m], {}, {}, {}, kModelColours[m], m == 5});
    for (const auto& [cm, cell] : e->by_distance) {
      if (cell.frames == 0) continue;
      s.x.push_back(cm);
      s.y.push_back(100.0 * cell.Mre());
    }
    tables += ModelTable(m, *e);
  }
  body += "<div class=\"charts\">" +
          SvgLineChart("ranging-mre-distance",
                       "MRE against the true distance (dashed: the "
                       "limit)",
                       series, "true distance (cm)", "MRE (%)") +
          "</div>\n" + summary.Render() + "<h3>Tables 2\u20134 per model</h3>\n" + tables;
  return HtmlSection("ranging", title, body);
}

}  // namespace hoikit
