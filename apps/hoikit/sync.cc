// hoikit sync SESSION: matches the cameras' frames by timestamps (seed 003 B.2) and
// estimates each camera's constant clock offset; writes sync/matches.csv and
// sync/offsets.csv (pipeline/sync_stage.h).
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/sync_stage.h"
#include "hoikit/report/sync_report.h"

namespace hoikit::cli {

int RunSync(int argc, char** argv) {
  CLI::App app("Match the cameras' frames by timestamps and estimate clock offsets",
               "hoikit sync");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, events, out;
  SyncStageOptions options;
  bool json = false, no_offsets = false;
  app.add_option("session", session, "Session folder (timestamps/<camera>.csv)")
      ->required();
  app.add_option("--reference", options.reference,
                 "Reference camera (default: the first)");
  app.add_option("--tolerance", options.sync.tolerance,
                 "Largest time between matched frames, seconds (TACO: 0.017)")
      ->capture_default_str();
  app.add_option("--events", events,
                 "CSV camera,t of a shared event (default: SESSION/sync/events.csv)");
  app.add_flag("--no-offsets", no_offsets, "Assume the clocks agree (offsets 0)");
  app.add_option("--out", out, "Output folder (default: SESSION/sync)");
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.sync.estimate_offsets = !no_offsets;
    options.events = events;
    options.out = out;
    const SyncSummary summary = SyncSession(session, options);
    LogSyncWarnings(summary);
    if (json) {
      std::printf("%s\n", SyncJson(summary).dump(2).c_str());
    } else {
      PrintSync(summary, stdout);
    }
    return 0;
  });
}

}  // namespace hoikit::cli
