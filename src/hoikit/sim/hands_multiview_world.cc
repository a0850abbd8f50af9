#include "hoikit/sim/hands_multiview_world.h"

#include <algorithm>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/multiview/view_set.h"
#include "hoikit/camera/camera_rigs.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/sim/hand_motion.h"

namespace hoikit {
namespace {

// Fingers whose four keypoints (MCP..tip, or CMC..tip for the thumb) a swap exchanges.
constexpr std::array<std::pair<int, int>, 4> kSwappableFingers = {
    {{0, 1}, {1, 2}, {2, 3}, {3, 4}}};

int FingerKeypoint(int finger, int joint) { return 1 + 4 * finger + joint; }

enum class GrossKind { kNone, kDisplaced, kFingerSwap, kHandSwap };

GrossKind DrawGross(Rng& random, double fraction) {
  if (random.Uniform() >= fraction) return GrossKind::kNone;
  const double u = random.Uniform();
  return u < 0.5   ? GrossKind::kDisplaced
         : u < 0.8 ? GrossKind::kFingerSwap
                   : GrossKind::kHandSwap;
}

// max_late_start limited to a quarter of the frames (hands_multiview_world.h).
int LateStartLimit(const HandsMultiviewOptions& options) {
  return std::min(options.max_late_start, (options.num_frames - 1) / 4);
}

}  // namespace

void HandsMultiviewOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, num_cameras,
                      num_cameras >= 2 && num_cameras <= 64);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, ring_radius, ring_radius > 0.3);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, num_frames, num_frames >= 2);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, fps, fps > 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, wrist_speed, wrist_speed >= 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, noise_px, noise_px >= 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, missing_fraction,
                      missing_fraction >= 0.0 && missing_fraction < 1.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, gross_fraction,
                      gross_fraction >= 0.0 && gross_fraction < 1.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, gross_min_px, gross_min_px >= 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, max_offset_s, max_offset_s >= 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, jitter_s, jitter_s >= 0.0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, drop_fraction,
                      drop_fraction >= 0.0 && drop_fraction < 0.5);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, max_late_start, max_late_start >= 0);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, held_object_radius,
                      held_object_radius >= 0.0 && held_object_radius < 0.2);
  const bool held_object_needs_mesh_hands = held_object_radius == 0.0 || mesh_hands;
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, held_object_needs_mesh_hands,
                      held_object_needs_mesh_hands);
  HOIKIT_CHECK_OPTION(HandsMultiviewOptions, grasp_palm_gap_m,
                      grasp_palm_gap_m < 0.1);
}

HandsMultiviewWorld MakeHandsMultiviewWorld(const HandsMultiviewOptions& options) {
  options.Check();
  HandsMultiviewWorld world;
  world.options = options;
  const bool box = options.rig == RigKind::kBox;
  RingRigOptions ring;
  ring.num_cameras = options.num_cameras;
  ring.radius_m = options.ring_radius;
  world.rig = box ? BoxRig() : RingRig(ring);
  const ViewSet views = ViewSet::FromRig(world.rig);
  for (int k = 0; k < options.num_frames; ++k) world.true_time.push_back(k / options.fps);

  // The two hands, facing each other across the workspace.
  std::array<std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>>, 2> hands;
  for (const HandSide side : {HandSide::kLeft, HandSide::kRight}) {
    HandMotionOptions motion;
    motion.seed = options.seed;
    motion.side = side;
    motion.wrist_speed = options.wrist_speed;
    const double sign = side == HandSide::kRight ? 1.0 : -1.0;
    motion.centre = box ? Eigen::Vector3d(0.06 * sign, 0.0, -0.02)
                        : Eigen::Vector3d(0.14 * sign, 0.0, 0.15);
    motion.forward = Eigen::Vector3d(-sign, 0.0, 0.0);
    motion.extent = box ? 0.04 : 0.08;
    const int s = side == HandSide::kLeft ? 0 : 1;
    if (!options.mesh_hands) {
      hands[s] = HandTrajectory(motion, world.true_time);
      continue;
    }
    world.hand_models[s] = options.hand_models[s]
                               ? options.hand_models[s]
                               : std::make_shared<const HandMeshModel>(StandInHandArrays(side));
    MeshHandMotion mesh = MeshHandTrajectory(motion, *world.hand_models[s], world.true_time);
    if (s == 1 && options.held_object_radius > 0.0 &&
        options.held_object_grip == HeldObjectGrip::kFingers) {
      GraspOptions grasp;
      grasp.radius = options.held_object_radius;
      grasp.palm_gap_m = options.grasp_palm_gap_m;
      grasp.open_closure = motion.close_min;
      grasp.max_closure = motion.close_max;
      world.held_object = GraspHeldObject(grasp, *world.hand_models[s], &mesh);
    }
    hands[s] = std::move(mesh.keypoints);
    world.mesh_truth.resize(options.num_frames);
    for (int k = 0; k < options.num_frames; ++k) {
      world.mesh_truth[k][s] = std::move(mesh.parameters[k]);
    }
  }
  world.truth.resize(options.num_frames);
  for (int k = 0; k < options.num_frames; ++k)
    world.truth[k] = {hands[0][k], hands[1][k]};
  if (options.held_object_radius > 0.0 && options.held_object_grip == HeldObjectGrip::kTouch) {
    std::vector<Eigen::Matrix3Xd> vertices;
    std::vector<Eigen::Matrix3d> rotations;
    for (int k = 0; k < options.num_frames; ++k) {
      const HandMeshParameters& p = world.mesh_truth[k][1];
      vertices.push_back(PoseHandMesh(*world.hand_models[1], HandPoseSpace{}, p).vertices);
      rotations.push_back(RotationFromAngleAxis(p.global_rotation));
    }
    world.held_object =
        PlaceHeldObject(options.held_object_radius, vertices, hands[1], rotations);
  }

  const int event_frame = options.num_frames / 3;
  const int late_start = LateStartLimit(options);
  for (int c = 0; c < views.size(); ++c) {
    Rng random = Rng::FromXorSeed(options.seed, 100 + static_cast<std::uint64_t>(c));
    const View& view = views.views[c];
    CameraCapture capture;
    capture.times.camera = view.name;
    capture.offset_s = random.Uniform(-options.max_offset_s, options.max_offset_s);
    capture.first_true_frame = random.Below(late_start + 1);
    const int last = options.num_frames - 1 - random.Below(late_start + 1);
    for (int k = capture.first_true_frame; k <= last; ++k) {
      const bool near_event = std::abs(k - event_frame) <= 1;
      if (!near_event && random.Uniform() < options.drop_fraction) continue;
      const std::int64_t frame = k - capture.first_true_frame;
      const double stamp = world.true_time[k] + capture.offset_s +
                           options.jitter_s * random.NormalUnpaired();
      capture.times.frames.push_back(frame);
      capture.times.t.push_back(stamp);
      if (k == event_frame) world.event_times[view.name] = stamp;

      KeypointFrame out;
      out.frame = frame;
      out.camera = view.name;
      out.t = stamp;
      std::array<std::string, 2> labels;
      for (int s = 0; s < 2; ++s) {
        const GrossKind gross = DrawGross(random, options.gross_fraction);
        // What the detector reports as hand s: normally hand s, the other hand when
        // the two are swapped; some fingers exchanged on a finger swap.
        std::array<Eigen::Vector3d, kNumHandKeypoints> source =
            world.truth[k][gross == GrossKind::kHandSwap ? 1 - s : s];
        if (gross == GrossKind::kFingerSwap) {
          const auto [a, b] = kSwappableFingers[random.Below(4)];
          for (int j = 0; j < 4; ++j) {
            std::swap(source[FingerKeypoint(a, j)], source[FingerKeypoint(b, j)]);
          }
        }
        HandDetection hand;
        hand.side = s == 0 ? HandSide::kLeft : HandSide::kRight;
        std::string label(kNumHandKeypoints, static_cast<char>(ViewLabel::kNotSeen));
        int seen = 0;
        double score_sum = 0.0;
        for (int i = 0; i < kNumHandKeypoints; ++i) {
          Eigen::Vector2d truth_pixel, pixel;
          const bool truth_ok =
              ProjectToView(view, world.truth[k][s][i], &truth_pixel, 0.05);
          const bool source_ok = ProjectToView(view, source[i], &pixel, 0.05);
          const double noise_x = random.NormalUnpaired(),
                       noise_y = random.NormalUnpaired();
          const bool dropped = random.Uniform() < options.missing_fraction;
          const double angle = random.Uniform(0.0, 2.0 * std::numbers::pi);
          const double distance = random.Uniform(40.0, 200.0);
          const bool displace = gross == GrossKind::kDisplaced && random.Uniform() < 0.5;
          const double score_draw = random.Uniform();
          if (!truth_ok || !source_ok || dropped || !view.camera.IsInside(truth_pixel)) {
            continue;
          }
          if (displace)
            pixel += distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
          pixel += options.noise_px * Eigen::Vector2d(noise_x, noise_y);
          if (!view.camera.IsInside(pixel)) continue;
          const bool is_gross = (pixel - truth_pixel).norm() > options.gross_min_px &&
                                (displace || gross == GrossKind::kFingerSwap ||
                                 gross == GrossKind::kHandSwap);
          const double score = is_gross ? 0.3 + 0.6 * score_draw : 0.6 + 0.4 * score_draw;
          hand.keypoints[i] = {pixel, score};
          label[i] =
              static_cast<char>(!is_gross                         ? ViewLabel::kGood
                                : displace                        ? ViewLabel::kDisplaced
                                : gross == GrossKind::kFingerSwap ? ViewLabel::kFingerSwap
                                                                  : ViewLabel::kHandSwap);
          ++seen;
          score_sum += score;
        }
        labels[s] = label;
        if (seen == 0) continue;
        hand.score = score_sum / seen;
        out.hands.push_back(hand);
      }
      capture.keypoints.push_back(std::move(out));
      capture.labels.push_back(labels);
    }
    world.cameras.push_back(std::move(capture));
  }
  return world;
}

}  // namespace hoikit
