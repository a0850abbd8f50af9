// hoikit sync SESSION: matches the cameras' frames by timestamps (seed 003 B.2) and
// estimates each camera's constant clock offset; writes sync/matches.csv and
// sync/offsets.csv.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "common.h"
#include "hoikit/core/logging.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "session_sync.h"

namespace hoikit::cli {

namespace fs = std::filesystem;

int RunSync(int argc, char** argv) {
  CLI::App app("Match the cameras' frames by timestamps and estimate clock offsets",
               "hoikit sync");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, reference, events, out;
  SyncOptions options;
  bool json = false, no_offsets = false;
  app.add_option("session", session, "Session folder (timestamps/<camera>.csv)")
      ->required();
  app.add_option("--reference", reference, "Reference camera (default: the first)");
  app.add_option("--tolerance", options.tolerance,
                 "Largest time between matched frames, seconds (TACO: 0.017)")
      ->capture_default_str();
  app.add_option("--events", events,
                 "CSV camera,t of a shared event (default: SESSION/sync/events.csv)");
  app.add_flag("--no-offsets", no_offsets, "Assume the clocks agree (offsets 0)");
  app.add_option("--out", out, "Output folder (default: SESSION/sync)");
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.estimate_offsets = !no_offsets;
    const fs::path dir = session;
    std::vector<std::string> order;
    std::error_code error;
    if (fs::exists(dir / "rig.yaml", error))
      order = ReadRigYaml(dir / "rig.yaml").rig.Names();
    const fs::path events_path =
        events.empty() ? dir / "sync" / "events.csv" : fs::path(events);
    const SyncResult result =
        SynchroniseSession(dir, order, reference, options, events_path);
    const fs::path out_dir = out.empty() ? dir / "sync" : fs::path(out);
    fs::create_directories(out_dir);
    WriteMatchesCsv(out_dir / "matches.csv", result);
    WriteOffsetsCsv(out_dir / "offsets.csv", result);
    const nlohmann::json summary = SyncJson(result, dir, options);
    for (const StreamSync& s : result.streams) {
      if (s.out_of_order > 0) {
        spdlog::warn("{}: {} frames out of timestamp order (sorted)", s.camera,
                     s.out_of_order);
      }
    }
    if (result.period_ambiguous) {
      spdlog::warn("no shared event: offsets are known only modulo the frame period");
    }
    if (json) {
      std::printf("%s\n", summary.dump(2).c_str());
      return 0;
    }
    std::printf("%zu rows, reference %s, frame period %.4f s, tolerance %.3f s\n",
                result.row_time.size(), summary["reference"].get<std::string>().c_str(),
                result.frame_period, options.tolerance);
    std::printf("%-10s %11s %7s %7s %7s %7s %9s %9s\n", "camera", "offset_ms", "frames",
                "matched", "dropped", "missing", "max_ms", "mean_ms");
    for (const StreamSync& s : result.streams) {
      std::printf("%-10s %11.3f %7d %7d %7d %7d %9.3f %9.3f\n", s.camera.c_str(),
                  1e3 * s.offset, s.num_frames, s.matched, s.dropped, s.missing,
                  1e3 * s.max_mismatch, 1e3 * s.mean_mismatch);
    }
    if (summary.contains("truth")) {
      std::printf(
          "ground truth: offset error <= %.3f ms (%.4f periods), %ld wrong matches\n",
          summary["truth"]["max_offset_error_ms"].get<double>(),
          summary["truth"]["max_offset_error_periods"].get<double>(),
          summary["truth"]["wrong_matches"].get<long>());
    }
    std::printf("wrote %s\n", (out_dir / "matches.csv").c_str());
    return 0;
  });
}

}  // namespace hoikit::cli
