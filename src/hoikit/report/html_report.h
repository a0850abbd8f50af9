// `hoikit report`: one self-contained HTML page per session, with seed 004 §6's
// tables and figures, the accuracy against the ground truth where the session has
// it, and an interactive 3D scene (docs/report.md). Everything is inlined: the
// charts as SVG (html_svg.h), the scene's data as JSON, the page's CSS and scripts
// (html_assets.h), so the page opens offline in any browser.
//
// The page checks itself when it loads (web/report/report.js): every chart has its
// marks, the 3D view has one frustum per camera and drew pixels, no script error;
// it writes the outcome into <div id="selfcheck" data-status="ok|fail">, which the
// headless-browser test reads.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/report/html_session_data.h"

namespace hoikit {

// The whole page: overview, calibration, camera poses, tracking, physics, hands,
// ranging, the 3D scene; absent parts say why.
std::string SessionReportHtml(const SessionReportData& data);

// What writing one report did.
struct HtmlReportOutcome {
  std::filesystem::path out;          // the page written
  std::size_t bytes = 0;              // its size
  double seconds = 0.0;               // reading the session and writing the page (wall)
  std::vector<std::string> problems;  // files that could not be read (each named)
  bool io_problem = false;            // one of them for the system's reason
};

// `hoikit report`: reads `session` (LoadSessionReportData) and writes its page to
// `out` atomically (empty: SESSION/report.html). Throws only when `session` is not a
// folder (kBadInput) or the page cannot be written (kIo); unreadable files are
// problems, and the page is still written.
HtmlReportOutcome WriteSessionReport(const std::filesystem::path& session,
                                     std::filesystem::path out = {});

// "report: PATH (N kB, T s)" on `out`; each problem on `err`.
void PrintHtmlReport(const HtmlReportOutcome& outcome, FILE* out, FILE* err);

}  // namespace hoikit
