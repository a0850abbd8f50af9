// hoikit hands triangulate SESSION: synchronised 2D hand keypoints of every camera ->
// 3D keypoints in the rig frame, by RANSAC over view pairs with a validity flag per
// view (seed 003 C.2, Eq. 3), refined by weighted least squares; measured against the
// ground truth of a synthetic session when it has one
// (pipeline/hands_triangulate_stage.h). --smooth refines the points over time with
// constant bone lengths (multiview/smooth_triangulation.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "option_names.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/hands_triangulate_stage.h"
#include "hoikit/report/hands_report.h"

namespace hoikit::cli {
namespace {

struct TriangulateArgs {
  std::string session, rig, keypoints, matches, out, method = "ransac", reference;
  double radius_px = 30.0, min_score = 0.05, tolerance = 0.017;
  bool scale_radius = false, no_adaptive = false, json = false;
  std::uint64_t seed = 0;
  bool smooth = false, no_bones = false, no_palm_edges = false;
  std::string formulation = "hoikit", loss = "cauchy";
  SmoothTriangulationOptions smoothing;
};

int Triangulate(const TriangulateArgs& args) {
  HandsTriangulateOptions options;
  if (!ParseRobustMethod(args.method, &options.triangulation.point.method)) {
    ThrowUsage("--method " + args.method + ": use ransac or subset");
  }
  options.rig = args.rig;
  options.keypoints = args.keypoints;
  options.matches = args.matches;
  options.out = args.out;
  options.triangulation.point.inlier_radius_px = args.radius_px;
  options.triangulation.adaptive.enabled = !args.no_adaptive;
  options.triangulation.seed = args.seed;
  options.scale_radius = args.scale_radius;
  options.batch.min_score = args.min_score;
  options.sync.tolerance = args.tolerance;
  options.reference = args.reference;
  options.smooth = args.smooth;
  options.smoothing = args.smoothing;
  options.smoothing.bone_lengths = !args.no_bones;
  options.smoothing.palm_edges = !args.no_palm_edges;
  if (!ParseSmoothLoss(args.loss, &options.smoothing.loss)) {
    ThrowUsage("--smooth-loss " + args.loss + ": use trivial, huber, cauchy or anipose");
  }
  if (args.formulation != "hoikit" && args.formulation != "anipose" &&
      args.formulation != "anipose-ransac") {
    ThrowUsage("--smooth-formulation " + args.formulation +
               ": use hoikit, anipose or anipose-ransac");
  }
  options.anipose_formulation = args.formulation != "hoikit";
  options.anipose.init_ransac = args.formulation == "anipose-ransac";
  const HandsTriangulateSummary summary =
      TriangulateHandSession(args.session, options, {LogSkippedKeypointLine});
  if (args.json) {
    std::printf("%s\n", HandsTriangulateJson(summary).dump(2).c_str());
  } else {
    PrintHandsTriangulate(summary, stdout);
  }
  return 0;
}

// "--accel-sigma: must be > 0, not 0" rather than CLI11's range message.
const CLI::Validator kPositive(
    [](std::string& value) {
      double x = 0.0;
      return CLI::detail::lexical_cast(value, x) && x > 0.0
                 ? std::string()
                 : "must be > 0, not " + value;
    },
    "> 0");

void AddSmoothOptions(CLI::App* sub, TriangulateArgs* args) {
  SmoothTriangulationOptions& o = args->smoothing;
  sub->add_flag("--smooth", args->smooth,
                "Refine the points over time: motion prior, constant bone lengths, "
                "robust reprojection on the valid views; fills short bracketed gaps");
  sub->add_option("--smooth-formulation", args->formulation,
                  "hoikit; anipose: aniposelib's triangulate_optim defaults (velocity "
                  "prior from the data, soft-l1 15 px on every detection, no bones); "
                  "anipose-ransac: the same on the views RANSAC kept")
      ->capture_default_str()
      ->check(CLI::IsMember({"hoikit", "anipose", "anipose-ransac"}));
  sub->add_option("--accel-sigma", o.acceleration_sigma,
                  "Motion prior: acceleration standard deviation per axis, m/s^2")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--smooth-order", o.temporal_order,
                  "Motion prior on the 2nd difference (2), the 1st (1) or none (0)")
      ->capture_default_str()
      ->check(CLI::Range(0, 2));
  sub->add_option("--velocity-sigma", o.velocity_sigma,
                  "Velocity standard deviation per axis with --smooth-order 1, m/s")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--bone-sigma", o.bone_sigma_m,
                  "Bone length standard deviation about its constant value, m")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_flag("--no-bones", args->no_bones, "No constant bone lengths");
  sub->add_flag("--no-palm-edges", args->no_palm_edges,
                "Bones only, not the palm's MCP-MCP edges");
  sub->add_option("--smooth-sigma-px", o.sigma_px,
                  "Detector noise per axis, px (0: each view's estimate)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--smooth-loss", args->loss,
                  "Robust 2D loss: trivial, huber, cauchy or anipose (per-axis soft-l1)")
      ->capture_default_str()
      ->check(CLI::IsMember({"trivial", "huber", "cauchy", "anipose"}));
  sub->add_option("--loss-scale", o.loss_scale,
                  "Scale of the robust loss, in noise standard deviations")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_flag("--smooth-all-views", o.all_views,
                "2D term on every detection, not only the views RANSAC kept");
  sub->add_option("--reclassify-rounds", o.reclassify_rounds,
                  "Re-classify the views against the smoothed points and solve again")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--max-gap-frames", o.max_gap_frames,
                  "Longest run of missing frames of a keypoint that is filled")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--max-gap-s", o.tracks.max_gap_s,
                  "Frames further apart than this start a new segment, s")
      ->capture_default_str()
      ->check(kPositive);
  sub->add_option("--frame-interval", o.tracks.frame_interval_s,
                  "Seconds between rows when the rows carry no times")
      ->capture_default_str()
      ->check(kPositive);
}

}  // namespace

void AddHandsTriangulate(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "triangulate", "3D hand keypoints from synchronised 2D keypoints (RANSAC)");
  auto args = std::make_shared<TriangulateArgs>();
  sub->add_option("session", args->session,
                  "Session folder: rig.yaml, keypoints/<camera>.jsonl, timestamps/")
      ->required();
  sub->add_option("--rig", args->rig, "Rig YAML (default: SESSION/rig.yaml)");
  sub->add_option("--keypoints", args->keypoints,
                  "Keypoint folder (default: SESSION/keypoints)");
  sub->add_option("--matches", args->matches,
                  "Sync matches CSV (default: SESSION/sync/matches.csv)");
  sub->add_option("--out", args->out,
                  "Output (default: SESSION/hands/keypoints3d.jsonl)");
  sub->add_option("--method", args->method, "ransac (seed 003) or subset (aniposelib)")
      ->capture_default_str();
  SetsField(sub->add_option("--radius-px", args->radius_px, "RANSAC inlier radius, pixels")
                ->capture_default_str(),
            "RobustTriangulationOptions::inlier_radius_px");
  sub->add_flag("--scale-radius", args->scale_radius,
                "Scale the radius from TACO's 4096-pixel images to the rig's");
  sub->add_flag("--no-adaptive", args->no_adaptive,
                "Skip the noise-adaptive second pass (seed 003's fixed radius only)");
  sub->add_option("--min-score", args->min_score, "Ignore keypoints scored below this")
      ->capture_default_str();
  sub->add_option("--tolerance", args->tolerance, "Sync tolerance when syncing here, s")
      ->capture_default_str();
  sub->add_option("--reference", args->reference, "Sync reference camera");
  sub->add_option("--seed", args->seed, "Seed of the RANSAC pair order");
  AddSmoothOptions(sub, args.get());
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Triangulate(*args); }; });
}

}  // namespace hoikit::cli
