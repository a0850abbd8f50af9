// hoikit range eval DIR: every ranging model against the ground truth of a hands-mono
// session, MRE (seed 000 Eq. 25) per distance and condition in the layout of Tables
// 2-4, and the physical limit (Cramér-Rao bound of the palm pose)
// (pipeline/range_eval_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/range_eval_stage.h"
#include "hoikit/report/range_report.h"

namespace hoikit::cli {

void AddRangeEval(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "eval", "MRE of model1-4, hoikit and the physical limit on a hands-mono session");
  struct Flags {
    std::string dir;
    bool json = false;
    std::string bias = "per_condition";
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("DIR", f->dir, "Session folder (hoikit simulate hands-mono --out DIR)")
      ->required();
  sub->add_flag("--json", f->json, "Print the summary as JSON");
  sub->add_option("--detector-bias", f->bias,
                  "Where hoikit's detector-bias correction comes from: per_condition "
                  "(each environment's labelled fit frames, else estimated online from "
                  "its own test stream without the truth), online (online only, fit "
                  "frames ignored), fit_frames (one estimate from all fit frames for "
                  "every environment), none")
      ->check(CLI::IsMember({"per_condition", "online", "fit_frames", "none"}))
      ->capture_default_str();
  sub->callback([action, f] {
    *action = [f] {
      RangeEvalOptions options;
      for (DetectorBiasSource s :
           {DetectorBiasSource::kNone, DetectorBiasSource::kFitFrames,
            DetectorBiasSource::kPerCondition, DetectorBiasSource::kOnline}) {
        if (DetectorBiasSourceName(s) == f->bias) {
          options.evaluation.detector_bias_source = s;
        }
      }
      const RangeEvalSummary summary = EvaluateRangingSession(f->dir, options);
      if (f->json) {
        std::printf("%s\n", RangeEvalJson(summary).dump(2).c_str());
      } else {
        PrintRangeEval(summary, stdout);
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
