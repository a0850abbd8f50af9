// hoikit simulate handover: hand-to-robot handover sequences with distractors, aligned
// depth, detections with detector-like noise and misses, the robot's stream and the
// ground truth per frame (pipeline/simulate_handover_stage.h; docs/handover.md).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "output_folder.h"
#include "hoikit/pipeline/simulate_handover_stage.h"
#include "hoikit/report/handover_report.h"

namespace hoikit::cli {

void AddSimulateHandover(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "handover", "Hand-to-robot handover sequences with depth and distractors");
  struct Flags {
    std::string out;
    bool force = false, json = false;
    HandoverSimSessionOptions options;
  };
  auto f = std::make_shared<Flags>();
  HandoverWorldOptions& w = f->options.world;
  sub->add_option("--out", f->out, "Output session folder")->required();
  sub->add_flag("--force", f->force, "Replace an earlier handover session in --out");
  sub->add_option("--seed", w.seed, "Random seed (the same seed gives the same files)")
      ->capture_default_str();
  sub->add_option("--sequences", w.sequences, "Handover sequences (~9 s each at 30 fps)")
      ->check(Between(1, 100))
      ->capture_default_str();
  sub->add_option("--fps", w.fps, "Frame rate, frames per second")
      ->check(Between(5.0, 240.0))
      ->capture_default_str();
  sub->add_option("--distractors", w.distractors,
                  "Objects behind the hand's path (overlapping it in the image, >= 0.38 m "
                  "behind it)")
      ->check(Between(0, 6))
      ->capture_default_str();
  sub->add_option("--depth-drop", w.depth_drop_probability,
                  "Share of frames whose depth image is missing")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--hand-miss", w.detector.hand_miss_probability,
                  "Share of frames in which the hand detector misses the hand")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--object-miss", w.detector.object_miss_probability,
                  "Share of frames in which a fully visible object is missed")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--keypoint-noise", w.detector.keypoint_noise,
                  "Object keypoint noise, fraction of the object's box diagonal (1 sigma)")
      ->check(Between(0.0, 0.5))
      ->capture_default_str();
  sub->add_option("--outliers", w.detector.outlier_probability,
                  "Share of object detections with one grossly wrong keypoint")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  sub->add_flag("--json", f->json, "Print a JSON summary");
  sub->callback([action, f] {
    *action = [f] {
      PrepareOutputFolder(f->out, f->force, "handover.json",
                          {"handover.json", "camera.yaml", "objects.csv", "detections",
                           "depth", "robot", "ground_truth", "handover"});
      const HandoverSimSessionSummary s = WriteHandoverSimSession(f->out, f->options);
      if (f->json) {
        std::printf("%s\n", SimulateHandoverJson(f->out, s).dump(2).c_str());
      } else {
        PrintSimulateHandover(f->out, s, stdout);
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
