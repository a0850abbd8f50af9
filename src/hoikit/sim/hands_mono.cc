#include "hoikit/sim/hands_mono.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {


Eigen::Matrix3d Rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The user's palm facing the device, fingers up: hand x → world x, y → -y, z → -z.
const Eigen::Matrix3d kWorldFromHandFacing = Eigen::Vector3d(1, -1, -1).asDiagonal();

std::string PoseName(HandPosePreset p) {
  switch (p) {
    case HandPosePreset::kOpen:
      return "open";
    case HandPosePreset::kRelaxed:
      return "relaxed";
    case HandPosePreset::kFist:
      return "fist";
    case HandPosePreset::kPointing:
      return "pointing";
  }
  return "open";
}

// Smooth motion parameters of one sequence.
struct Motion {
  double amp_h, amp_v, phase_h, phase_v;  // lateral angles (radians)
  double wobble, phase_w[3];              // orientation wobble (radians)
  double tilt_axis_angle = 0.0;           // complex segment: start of the axis sweep
};

Motion RandomMotion(Rng& rng) {
  Motion m;
  m.amp_h = rng.Uniform(0.08, 0.35);
  m.amp_v = rng.Uniform(0.05, 0.25);
  m.phase_h = rng.Uniform(0, 2 * std::numbers::pi);
  m.phase_v = rng.Uniform(0, 2 * std::numbers::pi);
  m.wobble = rng.Uniform(0.05, 0.15);
  for (double& p : m.phase_w) p = rng.Uniform(0, 2 * std::numbers::pi);
  m.tilt_axis_angle = rng.Uniform(0, 2 * std::numbers::pi);
  return m;
}

// The complex segment's palm tilt (seed 000 Fig. 8): at progress u in [0, 1) through
// the segment the palm is tilted by 45° + 25° u about an axis in the palm plane that
// turns by 180° over the segment, so every segment covers the whole range of tilts
// and directions (a hand rolling over while it closes or points).
Eigen::Matrix3d ComplexTilt(const Motion& m, double u) {
  const double a = m.tilt_axis_angle + std::numbers::pi * u;
  return Rot({std::cos(a), std::sin(a), 0.0}, (45.0 + 25.0 * u) * std::numbers::pi / 180.0);
}

struct Placement {
  Eigen::Matrix3d cam_from_hand;
  Eigen::Vector3d centre_in_cam;
};

std::array<Eigen::Vector3d, kNumHandKeypoints> Place(
    const std::array<Eigen::Vector3d, kNumHandKeypoints>& in_hand, const Placement& p) {
  std::array<Eigen::Vector3d, kNumHandKeypoints> out;
  for (int i = 0; i < kNumHandKeypoints; ++i)
    out[i] = p.cam_from_hand * in_hand[i] + p.centre_in_cam;
  return out;
}

bool InView(const Camera& camera,
            const std::array<Eigen::Vector3d, kNumHandKeypoints>& pts) {
  for (const auto& x : pts) {
    if (x.z() < 0.05) return false;
    if (!camera.IsInside(camera.ImgFromCam(x), 4.0)) return false;
  }
  return true;
}

HandsMonoFrame MakeFrame(const Camera& camera,
                         const std::array<Eigen::Vector3d, kNumHandKeypoints>& pts,
                         HandSide side, double size, const DetectorModel& detector,
                         bool occluded, Rng& rng) {
  HandsMonoFrame f;
  const DetectedHand d =
      DetectHand(camera, pts, side, size, detector, occluded, OcclusionModel{}, rng);
  f.keypoints.camera = "phone";
  f.keypoints.hands.push_back(d.detection);
  f.truth.keypoints_in_cam = pts;
  f.truth.palm_in_cam = PalmCentre(pts);
  f.truth.distance = f.truth.palm_in_cam.norm();
  f.truth.noise_px = d.noise_px;
  f.truth.occluded = d.occluded;
  f.truth.keypoint_noise_px = d.keypoint_noise_px;
  f.truth.world_noise_m = d.world_noise_m;
  const Eigen::Vector3d normal =
      ((pts[kIndexMcp] - pts[kWrist]).cross(pts[kPinkyMcp] - pts[kWrist]));
  f.truth.palm_tilt = std::acos(
      std::min(1.0, std::abs(normal.normalized().dot(f.truth.palm_in_cam.normalized()))));
  return f;
}

}  // namespace

void HandsMonoOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandsMonoOptions, subjects, subjects >= 1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, frames_per_sequence, frames_per_sequence >= 1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, size_spread,
                      size_spread >= 0 && size_spread < 0.5);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, complex_fraction,
                      complex_fraction >= 0 && complex_fraction <= 1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fit_subjects, fit_subjects >= 1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fit_frames, fit_frames >= 20);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fit_outdoor_fraction,
                      fit_outdoor_fraction >= 0 && fit_outdoor_fraction <= 1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fit_min_distance, fit_min_distance > 0.05);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fit_max_distance,
                      fit_max_distance > fit_min_distance);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, calibration_frames, calibration_frames >= 10);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, calibration_distance, calibration_distance > 0.1);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, fps, fps > 0);
  HOIKIT_CHECK_OPTION(HandsMonoOptions, focal, focal > 0);
  for (int d : distances_cm) {
    HOIKIT_CHECK_OPTION(HandsMonoOptions, d, d >= 10 && d <= 300);
  }
  indoor.Check();
  outdoor.Check();
}

HandsMonoSession SimulateHandsMono(const HandsMonoOptions& options) {
  options.Check();
  HandsMonoSession session;
  session.seed = options.seed;
  session.distances_cm = options.distances_cm;
  session.frames_per_sequence = options.frames_per_sequence;
  session.camera = Camera::Pinhole(CameraModel::kOpenCV, options.width, options.height,
                                   options.focal, options.focal,
                                   0.5 * (options.width - 1), 0.5 * (options.height - 1));
  session.camera.SetDistortion({options.k1, options.k2, 0.0, 0.0, 0.0});
  session.device = options.device;
  session.camera_height = options.camera_height;
  session.calibration_distance = options.calibration_distance;
  const Eigen::Matrix3d world_from_cam = RotationFromEuler(options.device);
  const Eigen::Matrix3d cam_from_world = world_from_cam.transpose();
  const Camera& camera = session.camera;

  Rng rng(options.seed, 1);
  const std::function<double()> normal = [&rng] { return rng.Normal(); };
  // Test subjects: sizes spread evenly over 1 ± spread (so every run covers small and
  // large hands), a little jitter, random side.
  std::vector<HandShape> shapes;
  for (int s = 0; s < options.subjects; ++s) {
    HandsMonoSubject subject;
    subject.id = s;
    const double u = options.subjects == 1 ? 0.5 : s / (options.subjects - 1.0);
    subject.size = 1.0 + options.size_spread * (2.0 * u - 1.0) * 0.9 +
                   rng.Uniform(-0.1, 0.1) * options.size_spread;
    subject.side = rng.Uniform() < 0.5 ? HandSide::kLeft : HandSide::kRight;
    shapes.push_back(SubjectHandShape(subject.size, options.bone_jitter, normal));
    session.subjects.push_back(subject);
  }

  // Calibration sequences (Algorithm 1): frontal to the camera, drifting to the centre.
  for (int s = 0; s < options.subjects; ++s) {
    HandsMonoSubject& subject = session.subjects[s];
    const HandArticulation art = PresetArticulation(HandPosePreset::kOpen, 0.03, normal);
    const auto in_hand = HandKeypointsInHand(shapes[s], art, subject.side);
    const double a0 = rng.Uniform(0, 2 * std::numbers::pi);
    const int settle = options.calibration_frames * 3 / 10;
    for (int f = 0; f < options.calibration_frames; ++f) {
      const double drift = f < settle ? 0.18 * (1.0 - f / double(settle)) : 0.0;
      const double jx = rng.Normal(), jy = rng.Normal();
      const double wx = rng.Normal(), wy = rng.Normal();
      // The palm plane at the calibration depth; the user centres the anchor box (the
      // keypoints' bounding box), not the palm, on the image (Algorithm 1 line 6).
      const double depth = options.calibration_distance;
      const Eigen::Vector2d target =
          Eigen::Vector2d(camera.cx(), camera.cy()) +
          options.focal * Eigen::Vector2d(drift * std::cos(a0) + 0.002 * jx,
                                          drift * std::sin(a0) + 0.002 * jy);
      Placement p{Eigen::Matrix3d(kWorldFromHandFacing * Rot({1, 0, 0}, 0.02 * wx) *
                                  Rot({0, 1, 0}, 0.02 * wy)),
                  Eigen::Vector3d(0, 0, depth)};
      for (int pass = 0; pass < 4; ++pass) {
        Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
        for (const auto& x : Place(in_hand, p)) {
          const Eigen::Vector2d px = camera.ImgFromCam(x);
          lo = lo.cwiseMin(px);
          hi = hi.cwiseMax(px);
        }
        p.centre_in_cam.head<2>() -= (0.5 * (lo + hi) - target) * depth / options.focal;
      }
      HandsMonoFrame frame = MakeFrame(camera, Place(in_hand, p), subject.side,
                                       subject.size, options.indoor, false, rng);
      if (rng.Uniform() < 0.1) frame.keypoints.hands[0].score = rng.Uniform(0.2, 0.5);
      frame.keypoints.frame = f;
      frame.keypoints.t = f / options.fps;
      frame.truth.sequence = "s" + std::to_string(s) + "_calibration";
      frame.truth.subject = s;
      frame.truth.condition = {
          static_cast<int>(std::lround(options.calibration_distance * 100)),
          Environment::kIndoor, false};
      frame.truth.pose = "open";
      subject.calibration.push_back(std::move(frame));
    }
  }

  // Test sequences.
  std::int64_t frame_id = 0;
  for (int s = 0; s < options.subjects; ++s) {
    const HandsMonoSubject& subject = session.subjects[s];
    for (int d_cm : options.distances_cm) {
      for (int env = 0; env < 2; ++env) {
        for (int occ = 0; occ < 2; ++occ) {
          // Every sequence ends with a complex pose (seed 000 Fig. 8) for the same share
          // of its frames, so every distance and condition holds the same mix of poses
          // and a per-distance MRE measures the distance, not the luck of the draw.
          const int complex_frames = static_cast<int>(
              std::lround(options.complex_fraction * options.frames_per_sequence));
          const int first_complex = options.frames_per_sequence - complex_frames;
          const HandPosePreset simple =
              rng.Uniform() < 0.5 ? HandPosePreset::kOpen : HandPosePreset::kRelaxed;
          const double u = rng.Uniform();
          const HandPosePreset hard = u < 0.34   ? HandPosePreset::kOpen
                                      : u < 0.67 ? HandPosePreset::kFist
                                                 : HandPosePreset::kPointing;
          const Motion m = RandomMotion(rng);
          const auto simple_in_hand = HandKeypointsInHand(
              shapes[s], PresetArticulation(simple, 0.05, normal), subject.side);
          const auto hard_in_hand = HandKeypointsInHand(
              shapes[s], PresetArticulation(hard, 0.05, normal), subject.side);
          const std::string name = "s" + std::to_string(s) + "_d" + std::to_string(d_cm) +
                                   (env == 0 ? "_indoor" : "_outdoor") +
                                   (occ == 0 ? "" : "_occ");
          for (int f = 0; f < options.frames_per_sequence; ++f) {
            const bool complex = f >= first_complex;
            const auto& in_hand = complex ? hard_in_hand : simple_in_hand;
            const double t = f / options.fps;
            const Eigen::Matrix3d tilt =
                complex ? ComplexTilt(m, (f - first_complex + 0.5) / complex_frames)
                        : Eigen::Matrix3d::Identity();
            const Eigen::Matrix3d world_from_hand =
                kWorldFromHandFacing * tilt *
                Rot({1, 0, 0}, m.wobble * std::sin(2 * std::numbers::pi * 0.31 * t + m.phase_w[0])) *
                Rot({0, 1, 0}, m.wobble * std::sin(2 * std::numbers::pi * 0.27 * t + m.phase_w[1])) *
                Rot({0, 0, 1}, m.wobble * std::sin(2 * std::numbers::pi * 0.19 * t + m.phase_w[2]));
            double shrink = 1.0;
            std::array<Eigen::Vector3d, kNumHandKeypoints> pts;
            for (int attempt = 0; attempt < 12; ++attempt, shrink *= 0.75) {
              const double th =
                  shrink * m.amp_h * std::sin(2 * std::numbers::pi * 0.23 * t + m.phase_h);
              const double tv =
                  shrink * m.amp_v * std::sin(2 * std::numbers::pi * 0.17 * t + m.phase_v);
              // Around the optical axis: the user keeps the hand in view.
              const Eigen::Vector3d dir_cam =
                  Eigen::Vector3d(std::tan(th), std::tan(tv), 1.0).normalized();
              Placement p{Eigen::Matrix3d(cam_from_world * world_from_hand),
                          0.01 * d_cm * dir_cam};
              pts = Place(in_hand, p);
              if (InView(camera, pts)) break;
            }
            HandsMonoFrame frame =
                MakeFrame(camera, pts, subject.side, subject.size,
                          env == 0 ? options.indoor : options.outdoor, occ == 1, rng);
            frame.keypoints.frame = frame_id;
            frame.keypoints.t = frame_id / options.fps;
            ++frame_id;
            frame.truth.sequence = name;
            frame.truth.subject = s;
            frame.truth.condition = {
                d_cm, env == 0 ? Environment::kIndoor : Environment::kOutdoor, occ == 1};
            frame.truth.pose = PoseName(complex ? hard : simple);
            frame.truth.complex = complex;
            session.test.push_back(std::move(frame));
          }
        }
      }
    }
  }

  // SNN fit data: other subjects, palm towards the device, along the world forward axis.
  std::vector<HandShape> fit_shapes;
  std::vector<double> fit_sizes;
  std::vector<HandSide> fit_sides;
  for (int s = 0; s < options.fit_subjects; ++s) {
    fit_sizes.push_back(
        rng.Uniform(1.0 - options.size_spread, 1.0 + options.size_spread));
    fit_sides.push_back(rng.Uniform() < 0.5 ? HandSide::kLeft : HandSide::kRight);
    fit_shapes.push_back(SubjectHandShape(fit_sizes.back(), options.bone_jitter, normal));
  }
  for (int f = 0; f < options.fit_frames; ++f) {
    const int s = f % options.fit_subjects;
    const double distance =
        rng.Uniform(options.fit_min_distance, options.fit_max_distance);
    const HandPosePreset preset =
        rng.Uniform() < 0.5 ? HandPosePreset::kOpen : HandPosePreset::kRelaxed;
    const auto in_hand = HandKeypointsInHand(
        fit_shapes[s], PresetArticulation(preset, 0.05, normal), fit_sides[s]);
    const double ox = rng.Uniform(-0.05, 0.05), oy = rng.Uniform(-0.05, 0.05);
    const double wx = rng.Normal(), wy = rng.Normal();
    const Eigen::Vector3d dir_world = Eigen::Vector3d(ox, oy, 1.0).normalized();
    Placement p{Eigen::Matrix3d(cam_from_world * kWorldFromHandFacing *
                                Rot({1, 0, 0}, 0.08 * wx) * Rot({0, 1, 0}, 0.08 * wy)),
                distance * (cam_from_world * dir_world)};
    // The hand's k-th frame is outdoors when k · fraction crosses an integer: each hand
    // gets its share, evenly spread over its frames.
    const int k = f / options.fit_subjects;
    const bool outdoor = std::floor((k + 1) * options.fit_outdoor_fraction) >
                         std::floor(k * options.fit_outdoor_fraction);
    HandsMonoFrame frame =
        MakeFrame(camera, Place(in_hand, p), fit_sides[s], fit_sizes[s],
                  outdoor ? options.outdoor : options.indoor, false, rng);
    frame.keypoints.frame = f;
    frame.keypoints.t = f / options.fps;
    frame.truth.sequence = "fit";
    frame.truth.subject = options.subjects + s;  // whose hand, not a test subject
    frame.truth.condition = {static_cast<int>(std::lround(distance * 100)),
                             outdoor ? Environment::kOutdoor : Environment::kIndoor,
                             false};
    frame.truth.pose = PoseName(preset);
    session.fit.push_back(std::move(frame));
  }
  return session;
}

LabelledFrame ToLabelledFrame(const HandsMonoFrame& frame) {
  LabelledFrame l;
  l.detection = frame.keypoints.hands.at(0);
  l.distance = frame.truth.distance;
  l.subject = frame.truth.subject;
  l.condition = frame.truth.condition;
  l.t = frame.keypoints.t;
  l.palm_in_cam = frame.truth.palm_in_cam;
  for (int j = 0; j < 5; ++j) {
    const int i = kPalmKeypoints[j];
    l.bound.palm_in_cam[j] = frame.truth.keypoints_in_cam[i];
    l.bound.noise_px[j] = frame.truth.keypoint_noise_px[i];
    l.bound.world_noise_m[j] = frame.truth.world_noise_m[i];
  }
  return l;
}

RangingDataset ToRangingDataset(const HandsMonoSession& session) {
  RangingDataset d;
  d.camera = session.camera;
  d.device = session.device;
  d.calibration_distance = session.calibration_distance;
  for (const auto& f : session.fit) d.fit.push_back(ToLabelledFrame(f));
  for (const auto& f : session.test) d.test.push_back(ToLabelledFrame(f));
  for (const auto& s : session.subjects) {
    std::vector<HandDetection> seq;
    std::vector<PalmBoundFrame> bound;
    for (const auto& f : s.calibration) {
      seq.push_back(f.keypoints.hands.at(0));
      bound.push_back(ToLabelledFrame(f).bound);
    }
    d.calibration.push_back(std::move(seq));
    d.calibration_bound.push_back(std::move(bound));
  }
  return d;
}

}  // namespace hoikit
