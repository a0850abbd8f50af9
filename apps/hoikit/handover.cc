// hoikit handover SESSION | --video F | --images DIR | --camera N: seed 002's handover
// perception on a handover session, or live on the networks' detections of each frame
// (pipeline/handover_live_stage.h) — the
// proximity gate with its reasons, the gated object's pose from its 9 keypoints with
// 1 sigma, the handover state and events, as JSON lines per frame; with ground truth,
// the accuracy (pipeline/handover_stage.h; docs/handover.md).
#include <cstdio>
#include <memory>
#include <sstream>

#include "command.h"
#include "common.h"
#include "frame_source_options.h"
#include "option_checks.h"
#include "stop_signal.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/handover_live_stage.h"
#include "hoikit/pipeline/handover_stage.h"
#include "hoikit/report/handover_live_report.h"
#include "hoikit/report/handover_report.h"

namespace hoikit::cli {
namespace {

struct HandoverArgs {
  std::string session, depth, objects, out, zone, depth_test = "interval", loss = "cauchy";
  bool no_depth = false, json = false;
  HandoverStageOptions options;
  CommonFlags common;
  // Live input (handover_live_stage.h).
  std::string video, images, camera_model, models, hand_model = "full";
  std::string hand_network, left_model, right_model;
  int camera = -1;
  HandoverLiveOptions live;
};


// hoikit handover --video | --images | --camera: JSON lines on stdout, the summary on
// stderr.
int RunLive(HandoverArgs& a) {
  if (!a.out.empty() || a.no_depth) {
    ThrowUsage("--no-depth and --out are for a SESSION; live input has depth only with "
               "--depth DIR and writes its lines to stdout");
  }
  const FrameStreamInput input = ChooseFrameSource(a.video, a.images, a.camera);
  HandoverLiveOptions& o = a.live;
  o.processing = a.options.processing;
  o.camera_yaml = a.camera_model;
  o.objects_csv = a.objects;
  o.depth_dir = a.depth;
  o.hand_network_spec = a.hand_network;
  o.hand_models = {a.left_model, a.right_model};
  o.networks.hands.models_dir = a.models;
  o.networks.hands.complexity =
      a.hand_model == "lite" ? ModelComplexity::kLite : ModelComplexity::kFull;
  HandoverLiveCallbacks callbacks;
  callbacks.on_frame = [](const HandoverLiveFrame& frame) {
    std::fputs((HandoverLiveFrameJson(frame) + "\n").c_str(), stdout);
    std::fflush(stdout);
  };
  callbacks.on_warning = [&](const std::string& w) {
    if (!a.common.quiet) std::fprintf(stderr, "warning: %s\n", w.c_str());
  };
  callbacks.stop = &StopOnInterrupt();
  const HandoverLiveSummary summary = RunHandoverLive(input, o, callbacks);
  if (a.json) {
    std::fprintf(stderr, "%s\n", HandoverLiveJson(summary).dump().c_str());
  } else if (!a.common.quiet) {
    PrintHandoverLive(summary, stderr);
  }
  return 0;
}

HandoverZone ParseZone(const std::string& text) {
  std::istringstream in(text);
  double v[6];
  char comma = 0;
  for (int i = 0; i < 6; ++i) {
    if (!(in >> v[i]) || (i < 5 && (!(in >> comma) || comma != ','))) {
      ThrowUsage("--zone must be xmin,ymin,zmin,xmax,ymax,zmax in metres (camera frame)");
    }
  }
  HandoverZone zone;
  zone.min_m = {v[0], v[1], v[2]};
  zone.max_m = {v[3], v[4], v[5]};
  if (!(zone.max_m.array() > zone.min_m.array()).all()) {
    ThrowUsage("--zone: each max must exceed its min");
  }
  return zone;
}

int Run(HandoverArgs& a) {
  ApplyCommonFlags(a.common);
  const int sources = !a.session.empty() + !a.video.empty() + !a.images.empty() +
                      (a.camera >= 0);
  if (sources != 1) {
    ThrowUsage("give exactly one of SESSION, --video F, --images DIR, --camera N");
  }
  HandoverStageOptions& o = a.options;
  o.depth_dir = a.depth;
  o.use_depth = !a.no_depth;
  o.objects_csv = a.objects;
  o.out_dir = a.out;
  o.processing.gate.depth_test = a.depth_test == "median" ? DepthTest::kMedian
                                                          : DepthTest::kInterval;
  o.processing.pose.loss = a.loss == "huber"  ? RobustLoss::kHuber
                           : a.loss == "none" ? RobustLoss::kNone
                                              : RobustLoss::kCauchy;
  if (!a.zone.empty()) {
    o.processing.states.zone = ParseZone(a.zone);
    o.zone_from_session = false;
  }
  if (a.session.empty()) return RunLive(a);
  if (!a.camera_model.empty() || !a.hand_network.empty()) {
    ThrowUsage("--camera-model and --hand-network are for live input; a SESSION has its "
               "camera.yaml and its detections");
  }
  HandoverStageCallbacks callbacks;
  callbacks.on_warning = [&](const std::string& w) {
    if (!a.common.quiet) std::fprintf(stderr, "warning: %s\n", w.c_str());
  };
  const HandoverStageSummary summary = RunHandover(a.session, o, callbacks);
  if (a.json) {
    std::printf("%s\n", HandoverJson(summary).dump(2).c_str());
  } else {
    PrintHandover(summary, stdout);
  }
  return 0;
}

}  // namespace

int RunHandover(int argc, char** argv) {
  CLI::App app("Handover perception: proximity gate, object pose from 9 "
               "keypoints, handover state and events, per frame",
               "hoikit handover");
  auto a = std::make_shared<HandoverArgs>();
  AddCommonFlags(app, &a->common);
  GateOptions& g = a->options.processing.gate;
  HandoverOptions& s = a->options.processing.states;
  KeypointPoseOptions& p = a->options.processing.pose;
  app.add_option("SESSION", a->session,
                 "Handover session folder (handover.json; hoikit simulate handover); or "
                 "one of --video, --images, --camera");
  app.add_option("--video", a->video,
                 "Live input: a video file (MJPG .avi always works); JSON lines per frame "
                 "on stdout, the summary on stderr");
  app.add_option("--images", a->images, "Live input: a folder of images, frames in name order");
  app.add_option("--camera", a->camera, "Live input: a camera by index (/dev/videoN; Ctrl-C stops)")
      ->check(AtLeast(0));
  app.add_option("--camera-model", a->camera_model,
                 "Live input: intrinsics YAML of the camera, its image size the frames' "
                 "(default: a pinhole guess, focal length = image width in pixels, so "
                 "positions are rough)");
  app.add_option("--models", a->models,
                 "Live input: folder of the converted models (default: the build tree's "
                 "models/)");
  app.add_option("--hand-model", a->hand_model,
                 "Live input: hand landmark model, full or lite")
      ->check(CLI::IsMember({"full", "lite"}))
      ->capture_default_str();
  app.add_option("--min-object-score", a->live.networks.objects.min_score,
                 "Live input: object detector probability for a box, 0-1")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--max-frames", a->live.frames.max_frames,
                 "Live input: stop after N frames (0: no limit)")
      ->check(AtLeast(0))
      ->capture_default_str();
  app.add_option("--images-fps", a->live.frames.images_fps,
                 "Live input: the frame rate an image folder stands for, frames/s")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--depth", a->depth,
                 "Aligned 16-bit depth PNGs in mm (0 = no depth). A SESSION: replacing "
                 "its own, DIR/<sequence>/NNNNNN.png or DIR/NNNNNN.png; live input: "
                 "frame i of a video or camera -> DIR/NNNNNN.png (i from 0), an image "
                 "folder's frames/NAME.jpg -> DIR/NAME.png (default: the session's own "
                 "depth; live input: none)");
  app.add_option("--hand-network", a->hand_network,
                 "Live input: a hand network's model-spec JSON (docs/handover.md): its "
                 "MANO parameters and keypoints for the gated hand of each gated frame "
                 "(default: none)");
  app.add_option("--left-model", a->left_model,
                 "Live input, --hand-network: the left hand's model (.hkm; default: "
                 "hoikit's stand-in, not MANO)");
  app.add_option("--right-model", a->right_model,
                 "Live input, --hand-network: the right hand's model (.hkm; default: "
                 "hoikit's stand-in, not MANO)");
  app.add_flag("--no-depth", a->no_depth, "Ignore depth: gate and positions without it");
  app.add_option("--objects", a->objects,
                 "Object class table (CSV class,size_x_m,size_y_m,size_z_m; default: the "
                 "session's objects.csv; live input: hoikit's table, docs/handover.md)");
  app.add_option("--out", a->out, "Output folder for <sequence>.jsonl (default SESSION/handover)");
  app.add_option("--overlap-frames", g.overlap_frames,
                 "Frames the hand and object boxes must overlap before gating")
      ->check(Between(1, 1000))
      ->capture_default_str();
  app.add_option("--min-overlap", g.min_overlap,
                 "Share of the object's box the hand's box must cover")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--depth-proximity", g.depth_proximity_m,
                 "Largest hand-object depth gap that gates, metres (the handover paper: 0.005; "
                 "real sensors: see docs/handover.md)")
      ->check(AtLeast(0.0))
      ->capture_default_str();
  app.add_option("--depth-release", g.depth_release_m,
                 "Hysteresis: a gated pair stays gated up to this hand-object depth gap, "
                 "metres (below --depth-proximity: no hysteresis)")
      ->check(AtLeast(0.0))
      ->capture_default_str();
  app.add_option("--depth-test", a->depth_test,
                 "interval: gap between the hand's and the object's depth ranges; "
                 "median: difference of their median depths")
      ->check(CLI::IsMember({"interval", "median"}))
      ->capture_default_str();
  app.add_option("--reach", g.reach_fraction,
                 "Geometric cue: the object's box grown by this share of its size per side "
                 "must hold --min-keypoints confident hand keypoints")
      ->check(AtLeast(0.0))
      ->capture_default_str();
  app.add_option("--min-keypoints", g.min_keypoints_in_reach,
                 "Confident hand keypoints inside the grown object box for the geometric cue")
      ->check(Between(0, 21))
      ->capture_default_str();
  app.add_option("--reach-score", g.reach_keypoint_score,
                 "Geometric cue: hand keypoints down to this score count (the object hides "
                 "the fingers behind it, which then score low)")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--min-hand-score", g.min_keypoint_score,
                 "Hand keypoints below this score are not used for the gate's depth")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--hand-thickness", g.hand_thickness_m,
                 "How far the hand extends behind the surface the depth camera sees, metres")
      ->check(AtLeast(0.0))
      ->capture_default_str();
  app.add_flag("--require-depth", g.require_depth,
               "Never gate a frame without usable depth (default: the other cues decide)");
  app.add_option("--on-frames", g.on_frames, "Frames with every cue met to switch the gate on")
      ->check(Between(1, 100))
      ->capture_default_str();
  app.add_option("--off-frames", g.off_frames, "Frames without to switch it off")
      ->check(Between(1, 100))
      ->capture_default_str();
  app.add_option("--approach-distance", s.approach_distance_m,
                 "Palm to object centre below which the hand approaches, metres")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--leave-distance", s.leave_distance_m,
                 "... above which it has left (hysteresis), metres")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--zone", a->zone,
                 "Handover zone xmin,ymin,zmin,xmax,ymax,zmax, metres, camera frame "
                 "(default: the session's)");
  app.add_option("--still-speed", s.still_speed_mps,
                 "Offer: the held object's speed below this, m/s")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--moving-speed", s.moving_speed_mps,
                 "... and moving again above this, m/s (hysteresis)")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--gripper-reach", s.gripper_reach_m,
                 "Transfer without a contact signal: gripper within this of the object, m")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--keypoint-sigma", p.sigma_px,
                 "Object keypoint noise of a confidence-1 keypoint, pixels")
      ->check(Above(0.0))
      ->capture_default_str();
  app.add_option("--min-confidence", p.min_confidence,
                 "Object keypoints below this confidence are rejected")
      ->check(Between(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--loss", a->loss, "Robust loss of the keypoint pose: cauchy, huber, none")
      ->check(CLI::IsMember({"cauchy", "huber", "none"}))
      ->capture_default_str();
  app.add_flag("--json", a->json, "Print a JSON summary (with ground truth: the accuracy)");
  return RunGuarded(app, argc, argv, [a] { return Run(*a); });
}

}  // namespace hoikit::cli
