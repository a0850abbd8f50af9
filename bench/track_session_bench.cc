// The track stage on a session, timed (20 steps x 4 cameras at 1920x1080 in
// at most 10 s on 2 cores, detection and solving reported apart), then compared with
// the session's ground truth when it has one. Prints the keys of `hoikit compare --json`
// and the stage's timing as one JSON document.
//
//   hoikit_track_session_bench SESSION [--rig RIG.yaml] [--threads N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/tracking/track_summary_json.h"
#include "hoikit/pipeline/track_compare.h"
#include "hoikit/pipeline/track_stage.h"
#include "hoikit/report/compare_report.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: hoikit_track_session_bench SESSION [--rig RIG] "
                 "[--threads N]\n");
    return 2;
  }
  hoikit::TrackStageOptions options;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rig")) options.rig = argv[i + 1];
    if (!std::strcmp(argv[i], "--threads")) hoikit::SetNumThreads(std::atoi(argv[i + 1]));
  }
  try {
    const hoikit::TrackStageSummary summary = hoikit::TrackSession(argv[1], options);
    nlohmann::json j = hoikit::TrackComparisonJson(hoikit::CompareTracking(argv[1]));
    const nlohmann::json full = hoikit::TrackSummaryJson(summary);
    j["track_timing_s"] = full["timing_s"];
    j["tables"] = full["tables"];
    j["track_object"] = full["object"];
    j["track_fingertips"] = full["fingertips"];
    j["missing_images"] = full["missing_images"];
    std::printf("%s\n", j.dump(2).c_str());
  } catch (const hoikit::Error& e) {
    std::fprintf(stderr, "%s\n", hoikit::FormatError(e).c_str());
    return e.exit_code();
  }
  return 0;
}
