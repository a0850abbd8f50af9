#include "hoikit/report/html_report.h"

#include <chrono>

#include "hoikit/core/atomic_file.h"
#include "hoikit/report/html_assets.h"
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_text.h"

namespace hoikit {

std::string SessionReportHtml(const SessionReportData& data) {
  const std::string name = data.root.filename().empty() ? data.root.parent_path().filename()
                                                         : data.root.filename();
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width\">"
      "<title>hoikit report: " + HtmlEscape(name) + "</title>\n<style>\n";
  page += ReportCss();
  page += "</style>\n<script>\n";
  page += ReportJs();  // first, so that it sees every later script's errors
  page += "</script>\n</head><body>\n<header><h1>hoikit report: " + HtmlEscape(name) +
          "</h1><div id=\"selfcheck\" data-status=\"pending\">self-check pending</div>"
          "</header>\n<main>\n";
  for (const std::string& section :
       {OverviewSection(data), CalibrationSection(data), CameraPosesSection(data),
        TrackingSection(data), PhysicsSection(data), HandsSection(data),
        RangingSection(data), SceneSection(data)})
    page += section;
  page += "</main>\n<script>\n";
  page += ReportSceneJs();
  page += "</script>\n</body></html>\n";
  return page;
}

HtmlReportOutcome WriteSessionReport(const std::filesystem::path& session,
                                     std::filesystem::path out) {
  const auto start = std::chrono::steady_clock::now();
  const SessionReportData data = LoadSessionReportData(session);
  const std::string page = SessionReportHtml(data);
  HtmlReportOutcome outcome;
  outcome.out = out.empty() ? session / "report.html" : std::move(out);
  WriteFileAtomic(outcome.out, page);
  outcome.bytes = page.size();
  outcome.problems = data.problems;
  outcome.io_problem = data.io_problem;
  outcome.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void PrintHtmlReport(const HtmlReportOutcome& outcome, FILE* out, FILE* err) {
  std::fprintf(out, "report: %s (%.0f kB, %.2f s)\n", outcome.out.string().c_str(),
               static_cast<double>(outcome.bytes) / 1024.0, outcome.seconds);
  for (const std::string& p : outcome.problems) {
    std::fprintf(err, "hoikit report: could not read %s\n", p.c_str());
  }
}

}  // namespace hoikit
