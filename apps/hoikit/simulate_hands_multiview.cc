// hoikit simulate hands-multiview: a synthetic multi-camera hand capture
// (pipeline/simulate_hands_multiview_stage.h) with timestamps, detector-like 2D
// keypoints and ground truth.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"
#include "output_folder.h"

namespace hoikit::cli {
namespace {

struct Args {
  std::string out, rig = "ring";
  HandsMultiviewOptions options;
  bool json = false, force = false, keypoint_hands = false;
  std::string left_model, right_model;
  std::string grip = "fingers";
};

int Simulate(const Args& args) {
  HandsMultiviewSessionOptions options;
  options.world = args.options;
  options.world.mesh_hands = !args.keypoint_hands;
  options.left_model = args.left_model;
  options.right_model = args.right_model;
  options.world.held_object_grip =
      args.grip == "touch" ? HeldObjectGrip::kTouch : HeldObjectGrip::kFingers;
  if (args.rig == "ring") {
    options.world.rig = RigKind::kRing;
  } else if (args.rig == "box") {
    options.world.rig = RigKind::kBox;
  } else {
    ThrowUsage("--rig " + args.rig + ": use ring or box");
  }
  options.Check();  // before the folder is touched
  PrepareOutputFolder(
      args.out, args.force, "ground_truth/keypoints3d.jsonl",
      {"rig.yaml", "timestamps", "sync", "keypoints", "ground_truth", "hands"});
  const HandsMultiviewSessionSummary s = WriteHandsMultiviewSession(args.out, options);
  const long views = s.hand_views, gross_views = s.gross_error_views;
  const nlohmann::json summary = {
      {"out", args.out},
      {"rig", args.rig},
      {"cameras", s.cameras},
      {"frames", s.frames},
      {"fps", options.world.fps},
      {"noise_px", options.world.noise_px},
      {"hand_views", views},
      {"gross_error_views", gross_views},
      {"gross_fraction", views > 0 ? static_cast<double>(gross_views) / views : 0.0},
      {"mesh_hands", s.mesh_hands},
      {"hand_models", s.mesh_hands ? nlohmann::json(s.hand_models) : nlohmann::json()}};
  if (args.json) {
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    std::printf("%d cameras, %d frames, %ld hand views (%ld with gross errors) -> %s\n",
                s.cameras, s.frames, views, gross_views, args.out.c_str());
  }
  return 0;
}

}  // namespace

void AddSimulateHandsMultiview(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "hands-multiview", "Two hands seen by a camera ring (TACO) or the box, with truth");
  auto args = std::make_shared<Args>();
  HandsMultiviewOptions& o = args->options;
  sub->add_option("--out", args->out, "Output session folder (created; must be empty)")
      ->required();
  sub->add_option("--rig", args->rig, "ring (12 cameras around a table) or box (4)")
      ->capture_default_str();
  sub->add_option("--cameras", o.num_cameras, "Cameras in the ring")
      ->capture_default_str();
  sub->add_option("--frames", o.num_frames, "Capture instants")->capture_default_str();
  sub->add_option("--fps", o.fps, "Frame rate")->capture_default_str();
  sub->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  sub->add_option("--noise-px", o.noise_px, "Detector noise per axis, pixels")
      ->capture_default_str();
  sub->add_option("--gross", o.gross_fraction, "Fraction of hand views with gross errors")
      ->capture_default_str();
  sub->add_option("--missing", o.missing_fraction, "Fraction of keypoints not detected")
      ->capture_default_str();
  sub->add_option("--max-offset", o.max_offset_s, "Clock offsets up to +-this, seconds")
      ->capture_default_str();
  sub->add_option("--jitter", o.jitter_s, "Timestamp jitter, seconds")
      ->capture_default_str();
  sub->add_option("--drop", o.drop_fraction, "Fraction of frames lost")
      ->capture_default_str();
  sub->add_option("--wrist-speed", o.wrist_speed, "Mean wrist speed, m/s")
      ->capture_default_str();
  sub->add_flag("--force", args->force,
                "Write into a non-empty folder, replacing an earlier session there");
  sub->add_flag("--keypoint-hands", args->keypoint_hands,
                "Drive the hands by the kinematic 21-keypoint hand instead of a hand "
                "mesh model (no mesh truth)");
  sub->add_option("--left-model", args->left_model,
                  "Left hand's model file (.hkm, hoikit hand-model import; default: "
                  "hoikit's stand-in)");
  sub->add_option("--right-model", args->right_model,
                  "Right hand's model file (.hkm; default: hoikit's stand-in)");
  sub->add_option("--held-object-radius", o.held_object_radius,
                  "The right hand holds a sphere of this radius, metres (0: none): "
                  "object/object.ply and object/poses.csv")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.2));
  sub->add_option("--held-object-grip", args->grip,
                  "How the right hand holds it: fingers (closes each finger until it "
                  "touches the sphere, fingertips on its surface as in a grasp) or touch "
                  "(the sphere touches the open hand's nearest vertex only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fingers", "touch"}));
  sub->add_option("--grasp-palm-gap", o.grasp_palm_gap_m,
                  "With --held-object-grip fingers: the gap between the open hand's "
                  "palm side and the sphere before the fingers close, metres (< 0: the one of 0, "
                  "5, .., 40 mm at which most fingertips touch it)")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 0.1));
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Simulate(*args); }; });
}

}  // namespace hoikit::cli
