#include "hoikit/report/run_report.h"

#include "hoikit/report/calibrate_report.h"
#include "hoikit/report/locate_report.h"
#include "hoikit/report/track_report.h"

namespace hoikit {

nlohmann::json RunJson(const RunSummary& summary) {
  nlohmann::json json;
  json["calibrate"] = CalibrateJson(summary.calibrate);
  json["locate"] = LocateJson(summary.locate);
  if (summary.Tracked()) json["track"] = TrackJson(summary.track);
  json["timing_s"] = {{"calibrate", summary.calibrate.seconds},
                      {"locate", summary.locate.seconds},
                      {"track", summary.track.seconds},
                      {"total", summary.seconds}};
  return json;
}

void PrintRun(const RunSummary& summary, FILE* out) {
  PrintCalibrate(summary.calibrate, out);
  std::fprintf(out, "\n");
  PrintLocate(summary.locate, out);
  if (summary.Tracked()) {
    std::fprintf(out, "\n");
    PrintTrack(summary.track, out);
  }
  std::fprintf(out, "\nrun: %.2f s\n", summary.seconds);
}

void PrintRunReport(const RunSummary& summary, bool json, FILE* out) {
  if (json) {
    std::fprintf(out, "%s\n", RunJson(summary).dump(2).c_str());
  } else {
    PrintRun(summary, out);
  }
  for (const std::string& warning : summary.locate.warnings) {
    std::fprintf(stderr, "hoikit run: locate: warning: %s\n", warning.c_str());
  }
  for (const std::string& warning : summary.track.warnings) {
    std::fprintf(stderr, "hoikit run: track: warning: %s\n", warning.c_str());
  }
}

}  // namespace hoikit
