// hoikit hands triangulate SESSION: synchronised 2D hand keypoints of every camera ->
// 3D keypoints in the rig frame, by RANSAC over view pairs with a validity flag per
// view (seed 003 C.2, Eq. 3), refined by weighted least squares; measured against the
// ground truth of a synthetic session when it has one
// (pipeline/hands_triangulate_stage.h).
#include <cstdio>
#include <memory>

#include "commands.h"
#include "common.h"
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
  const HandsTriangulateSummary summary =
      TriangulateHandSession(args.session, options, {LogSkippedKeypointLine});
  if (args.json) {
    std::printf("%s\n", HandsTriangulateJson(summary).dump(2).c_str());
  } else {
    PrintHandsTriangulate(summary, stdout);
  }
  return 0;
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
  sub->add_option("--radius-px", args->radius_px, "RANSAC inlier radius, pixels")
      ->capture_default_str();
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
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Triangulate(*args); }; });
}

}  // namespace hoikit::cli
