// hoikit hands fit SESSION: a hand mesh model (hoikit's stand-in by default, or the
// user's MANO converted by `hoikit hand-model import`) fitted to each hand of a
// multi-view session with seed 003's losses (C.3, Eq. 4-9): 2D keypoints of the valid
// views, the triangulated keypoints, angle limits, temporal smoothness, a shape prior
// (pipeline/hands_fit_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/hands_fit_stage.h"
#include "hoikit/report/hand_fit_report.h"
#include "hoikit/report/hands_report.h"

namespace hoikit::cli {
namespace {

struct FitArgs {
  std::string session, out, left_model, right_model, reference;
  double radius_px = 30.0, min_score = 0.05, tolerance = 0.017;
  bool smooth = false, meshes = false, json = false;
  bool no_2d = false, no_3d = false, no_angles = false, no_temporal = false;
  bool fixed_shape = false, no_joint = false;
  bool no_penetration = false, no_attraction = false, no_tip_contact = false;
  std::string object_mesh, object_poses;
  HandFitOptions fit;
};

int Fit(const FitArgs& args) {
  HandsFitOptions options;
  options.triangulate.triangulation.point.inlier_radius_px = args.radius_px;
  options.triangulate.batch.min_score = args.min_score;
  options.triangulate.sync.tolerance = args.tolerance;
  options.triangulate.reference = args.reference;
  options.triangulate.smooth = args.smooth;
  options.fit = args.fit;
  options.fit.use_2d = !args.no_2d;
  options.fit.use_3d = !args.no_3d;
  options.fit.use_angle_limits = !args.no_angles;
  options.fit.use_temporal = !args.no_temporal;
  options.fit.estimate_shape = !args.fixed_shape;
  options.fit.joint = !args.no_joint;
  if (options.fit.estimate_shape && !options.fit.joint) {
    ThrowUsage("--no-joint needs --fixed-shape: the shape is estimated in the joint pass");
  }
  if (!options.fit.use_2d && !options.fit.use_3d) {
    ThrowUsage("--no-2d with --no-3d leaves nothing to fit");
  }
  options.models = {args.left_model, args.right_model};
  options.out = args.out;
  options.meshes = args.meshes;
  options.object_mesh = args.object_mesh;
  options.object_poses = args.object_poses;
  options.fit.use_penetration = !args.no_penetration;
  options.fit.use_attraction = !args.no_attraction;
  options.fit.use_tip_contact = !args.no_tip_contact;
  if (args.object_mesh.empty() != args.object_poses.empty()) {
    ThrowUsage("--object and --object-poses go together");
  }
  const HandsFitSummary summary =
      FitHandSession(args.session, options, {LogSkippedKeypointLine});
  if (args.json) {
    std::printf("%s\n", HandsFitJson(summary).dump(2).c_str());
  } else {
    PrintHandsFit(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddHandsFit(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "fit", "Fit a hand mesh model to every hand (seed 003 C.3: 2D, 3D, angle, temporal)");
  auto args = std::make_shared<FitArgs>();
  HandFitOptions& o = args->fit;
  sub->add_option("session", args->session,
                  "Session folder: rig.yaml, keypoints/<camera>.jsonl, timestamps/")
      ->required();
  sub->add_option("--out", args->out, "Output (default: SESSION/hands/hand_fit.jsonl)");
  sub->add_option("--left-model", args->left_model,
                  "Left hand's model (.hkm; default: hoikit's stand-in, not MANO)");
  sub->add_option("--right-model", args->right_model,
                  "Right hand's model (.hkm; default: hoikit's stand-in, not MANO)");
  sub->add_flag("--meshes", args->meshes,
                "Also write hands/meshes/<side>_<frame>.ply, one mesh per frame and hand");
  sub->add_option("--pca", o.space.pca_components,
                  "Pose as this many PCA coefficients (0: 45 axis-angles)")
      ->capture_default_str()
      ->check(CLI::Range(0, 45));
  sub->add_flag("--flat-hand-mean", o.space.flat_hand_mean,
                "Pose relative to the flat hand, not the model's mean pose");
  sub->add_option("--sigma-px", o.sigma_2d_px, "2D keypoint noise per axis, pixels")
      ->capture_default_str()
      ->check(AtLeast(1e-6));
  sub->add_option("--sigma-3d", o.sigma_3d_m, "Triangulated keypoint noise, metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--cauchy", o.cauchy_2d,
                  "Cauchy scale of the 2D term, in sigmas (0: squared loss)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--remask-sigmas", o.remask_sigmas,
                  "Validity mask drawn again from the fitted model: observations within "
                  "this many sigmas (--sigma-px, --sigma-3d) are valid (0: the "
                  "triangulation's mask, seed 003's Eq. 6)")
      ->capture_default_str()
      ->check(AtLeast(0));
  sub->add_option("--step-sigma", o.translation_step_sigma_m,
                  "Wrist translation step between frames (Eq. 9), metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--pose-accel-sigma", o.pose_acceleration_sigma,
                  "Pose acceleration between frames (Eq. 9), radians per frame^2")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--min-keypoints", o.min_keypoints,
                  "Triangulated keypoints a frame needs to be fitted (else skipped)")
      ->capture_default_str()
      ->check(CLI::Range(3, 21));
  sub->add_option("--object", args->object_mesh,
                  "A held object's closed mesh (PLY, object frame, metres): fit with "
                  "penetration (Eq. 11) and attraction (Eq. 10)");
  sub->add_option("--object-poses", args->object_poses,
                  "The object's rig_from_object per frame of the sync reference camera "
                  "(CSV frame,mesh,tx,ty,tz,qw,qx,qy,qz, mesh o; a simulated session's "
                  "object/poses.csv)");
  sub->add_option("--penetration-sigma", o.penetration_sigma_m,
                  "With --object: penetration depth per sigma (Eq. 11), metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--attraction-sigma", o.attraction_sigma_m,
                  "With --object: attraction offset per sigma (Eq. 10), metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--tip-contact-sigma", o.tip_contact_sigma_m,
                  "With --object: a fingertip's distance to the object's surface per "
                  "sigma in the fingertip contact term, metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--tip-contact-radius", o.tip_contact_radius_m,
                  "With --object: fingertips within this distance of the surface are "
                  "pulled onto it (Tukey cut-off; farther ones are not), metres")
      ->capture_default_str()
      ->check(AtLeast(1e-9));
  sub->add_option("--contact-rounds", o.contact_rounds,
                  "With --object: rounds of contact pairs found again and solved")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  sub->add_flag("--no-penetration", args->no_penetration,
                "With --object: without the penetration term (Eq. 11)");
  sub->add_flag("--no-attraction", args->no_attraction,
                "With --object: without the attraction term (Eq. 10)");
  sub->add_flag("--no-tip-contact", args->no_tip_contact,
                "With --object: without the fingertip contact term (point to surface)");
  sub->add_flag("--no-2d", args->no_2d, "Without the 2D term (Eq. 6)");
  sub->add_flag("--no-3d", args->no_3d, "Without the 3D term (Eq. 7)");
  sub->add_flag("--no-angle-limits", args->no_angles, "Without the angle limits (Eq. 8)");
  sub->add_flag("--no-temporal", args->no_temporal, "Without the temporal term (Eq. 9)");
  sub->add_flag("--fixed-shape", args->fixed_shape,
                "Keep the shape at the mean (betas 0) instead of estimating it");
  sub->add_flag("--no-joint", args->no_joint,
                "Sequential warm-started fit only, no joint pass (needs --fixed-shape)");
  sub->add_option("--radius-px", args->radius_px, "Triangulation: RANSAC inlier radius, px")
      ->capture_default_str();
  sub->add_option("--min-score", args->min_score, "Ignore keypoints scored below this")
      ->capture_default_str();
  sub->add_option("--tolerance", args->tolerance, "Sync tolerance when syncing here, s")
      ->capture_default_str();
  sub->add_option("--reference", args->reference, "Sync reference camera");
  sub->add_flag("--smooth", args->smooth,
                "Fit to the triangulation refined over time (hands triangulate --smooth)");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Fit(*args); }; });
}

}  // namespace hoikit::cli
