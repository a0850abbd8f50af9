// hoikit simulate hands-mono: the monocular hand-ranging world of seed 000 with ground
// truth (pipeline/simulate_hands_mono_stage.h; files: io/ranging/hands_mono_files.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/simulate_hands_mono_stage.h"
#include "output_folder.h"

namespace hoikit::cli {

void AddSimulateHandsMono(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "hands-mono",
      "Hand keypoint sequences at 20-100 cm from a phone camera (seed 000)");
  struct Flags {
    std::string out;
    HandsMonoOptions options;
    double indoor_sigma = -1, outdoor_sigma = -1, indoor_blur = -1, outdoor_blur = -1;
    bool json = false, force = false;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("--out", f->out, "Output session folder (created; must be empty)")
      ->required();
  sub->add_option("--seed", f->options.seed, "Random seed (same seed, same bytes)");
  sub->add_option("--subjects", f->options.subjects, "Test subjects")
      ->check(AtLeast(1));
  sub->add_option("--frames-per-distance", f->options.frames_per_sequence,
                  "Frames per subject, distance, environment and occlusion")
      ->check(AtLeast(1));
  sub->add_option("--distances-cm", f->options.distances_cm,
                  "True distances (cm), e.g. 20,30,40")
      ->delimiter(',');
  sub->add_option(
         "--complex-fraction", f->options.complex_fraction,
         "Share of each sequence in a complex pose (tilt 45-70°, fist, pointing)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--indoor-noise-px", f->indoor_sigma,
                  "Indoor keypoint noise floor σ (image px, default 0.5)");
  sub->add_option("--outdoor-noise-px", f->outdoor_sigma,
                  "Outdoor keypoint noise floor σ (image px, default 1.0)");
  sub->add_option("--indoor-blur-px", f->indoor_blur,
                  "Indoor detector contraction from image blur (image px, default 3.5)");
  sub->add_option("--outdoor-blur-px", f->outdoor_blur,
                  "Outdoor detector contraction from image blur (image px, default 4.5)");
  sub->add_option("--calibration-frames", f->options.calibration_frames,
                  "Frames of each subject's Algorithm 1 sequence");
  sub->add_option("--fit-frames", f->options.fit_frames, "Frames for the SNN fit");
  sub->add_option("--fit-outdoor-fraction", f->options.fit_outdoor_fraction,
                  "Share of the fit frames taken outdoors, each fit hand in both "
                  "environments (0-1, default 0.5; 0: indoor fit frames only)");
  sub->add_flag("--force", f->force,
                "Write into a non-empty folder, replacing an earlier session there");
  sub->add_flag("--json", f->json, "Print a JSON summary");
  sub->callback([action, f] {
    *action = [f] {
      if (f->indoor_sigma >= 0) f->options.indoor.sigma_px = f->indoor_sigma;
      if (f->outdoor_sigma >= 0) f->options.outdoor.sigma_px = f->outdoor_sigma;
      if (f->indoor_blur >= 0) f->options.indoor.bias_px = f->indoor_blur;
      if (f->outdoor_blur >= 0) f->options.outdoor.bias_px = f->outdoor_blur;
      HandsMonoSessionOptions options;
      options.world = f->options;
      options.Check();  // before the folder is touched
      PrepareOutputFolder(f->out, f->force, "session.json",
                          {"session.json", "camera.yaml", "keypoints", "ground_truth"});
      const HandsMonoSessionSummary s = WriteHandsMonoSession(f->out, options);
      if (f->json) {
        std::printf(
            "{\"out\": \"%s\", \"test_frames\": %zu, \"fit_frames\": %zu, "
            "\"subjects\": %zu}\n",
            f->out.c_str(), s.test_frames, s.fit_frames, s.subjects);
      } else {
        std::printf(
            "wrote %s: %zu test frames, %zu fit frames, %zu subjects with "
            "calibration sequences\n",
            f->out.c_str(), s.test_frames, s.fit_frames, s.subjects);
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
