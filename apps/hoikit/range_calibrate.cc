// hoikit range calibrate: a subject's palm from Algorithm 1's sequence (seed 000 §3.3)
// and, optionally, the paper models' SNN fitted on frames with known distances
// (pipeline/range_calibrate_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/range_calibrate_stage.h"
#include "hoikit/report/range_report.h"
#include "range_common.h"

namespace hoikit::cli {

void AddRangeCalibrate(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "calibrate", "Subject palm (Algorithm 1) and optional SNN fit -> calibration JSON");
  struct Flags {
    std::string camera, keypoints, fit_keypoints, fit_truth, out, device;
    double distance = 0.0;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("--camera", f->camera, "Intrinsics YAML")->required();
  sub->add_option("--keypoints", f->keypoints,
                  "Algorithm 1 sequence: the hand frontal, its box centred (JSON lines)")
      ->required();
  sub->add_option("--distance", f->distance,
                  "Metres from the lens to the frontal palm during the sequence")
      ->required()
      ->check(Above(0));
  sub->add_option("--fit-keypoints", f->fit_keypoints,
                  "Frames with known distances for the SNN (JSON lines)");
  sub->add_option("--fit-truth", f->fit_truth,
                  "One {\"distance_m\": d} per --fit-keypoints line");
  sub->add_option("--device", f->device,
                  "Device orientation yaw,pitch,roll in degrees (intrinsic z-y-x)");
  sub->add_option("--out", f->out,
                  "Calibration JSON to write; '-' = stdout (the summary then goes to "
                  "stderr)")
      ->required();
  sub->add_flag("--json", f->json, "Print a JSON summary");
  sub->callback([action, f] {
    *action = [f] {
      RangeCalibrateOptions options;
      options.distance_m = f->distance;
      // The device orientation serves only the SNN fit.
      if (!f->fit_keypoints.empty()) options.device = ParseDevice(f->device);
      const RangeCalibrateSummary summary = CalibrateRanging(
          {f->camera, f->keypoints, f->fit_keypoints, f->fit_truth, f->out}, options);
      // With the calibration on stdout (--out -), the summary goes to stderr.
      FILE* where = f->out == "-" ? stderr : stdout;
      if (f->json) {
        std::fprintf(where, "%s\n", RangeCalibrateJson(summary).dump(2).c_str());
      } else {
        PrintRangeCalibrate(summary, where);
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
