// hoikit compare SESSION: results/ against ground_truth/ of a synthetic session.
// hoikit compare --rig EST.yaml --truth GT.yaml: one rig file against the true one
// (hoikit compare DIR does that for a folder of hoikit simulate board-rig).
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "calib_report.h"
#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "track_print.h"

namespace hoikit::cli {

int RunCompare(int argc, char** argv) {
  CLI::App app("Compare a synthetic session's results with its ground truth",
               "hoikit compare");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, rig, truth;
  bool json = false;
  app.add_option("session", session,
                 "Synthetic session folder (hoikit simulate box), or a folder of hoikit "
                 "simulate board-rig (compares its results/rig.yaml)");
  app.add_option(
      "--rig", rig,
      "A rig YAML to compare (e.g. from hoikit calibrate --images with several "
      "cameras), instead of a session");
  app.add_option("--truth", truth,
                 "The true rig YAML for --rig (e.g. ground_truth/rig.yaml of hoikit "
                 "simulate board-rig)");
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    // A folder of `hoikit simulate board-rig`: its results/rig.yaml (where the
    // printed calibrate command writes it) against its ground truth.
    std::error_code ec;
    if (!session.empty() && rig.empty() && truth.empty() &&
        std::filesystem::exists(std::filesystem::path(session) / "board_rig.yaml", ec)) {
      rig = (std::filesystem::path(session) / "results" / "rig.yaml").string();
      truth = (std::filesystem::path(session) / "ground_truth" / "rig.yaml").string();
      session.clear();
    }
    if (!rig.empty() || !truth.empty()) {
      if (rig.empty() || truth.empty() || !session.empty()) {
        ThrowUsage("--rig and --truth go together, without a SESSION",
                   "hoikit compare --rig EST.yaml --truth GT.yaml");
      }
      const CompareSummary summary = CompareRigFiles(rig, truth);
      if (json) {
        std::printf("%s\n", CompareJson(summary, {}).dump(2).c_str());
      } else {
        PrintCompare(summary, stdout);
      }
      return 0;
    }
    if (session.empty()) {
      ThrowUsage("give a SESSION, or --rig EST.yaml --truth GT.yaml",
                 "hoikit compare --help");
    }
    const CompareSummary summary = CompareSession(session);
    if (json) {
      nlohmann::json out = CompareJson(summary, {});
      AddTrackComparisonJson(session, &out);  // issue 4
      std::printf("%s\n", out.dump(2).c_str());
    } else {
      PrintCompare(summary, stdout);
      PrintTrackComparison(session, stdout);  // issue 4
    }
    return 0;
  });
}

}  // namespace hoikit::cli
