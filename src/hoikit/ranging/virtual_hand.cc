#include "hoikit/ranging/virtual_hand.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/ranging/detector_bias.h"

namespace hoikit {

std::optional<PalmTriangle> PixelTriangle(const PalmObservation& obs) {
  const auto a = obs.PixelDistance(kIndexMcp, kPinkyMcp);
  const auto b = obs.PixelDistance(kWrist, kPinkyMcp);
  const auto c = obs.PixelDistance(kWrist, kIndexMcp);
  if (!a || !b || !c || *a <= 0 || *b <= 0 || *c <= 0) return std::nullopt;
  return PalmTriangle{*a, *b, *c};
}

void CalibrationSelectionOptions::Check() const {
  HOIKIT_CHECK_OPTION(CalibrationSelectionOptions, min_hand_score,
                      min_hand_score >= 0 && min_hand_score <= 1);
  HOIKIT_CHECK_OPTION(CalibrationSelectionOptions, max_centre_offset,
                      max_centre_offset > 0);
}

bool IsCalibrationFrame(const HandDetection& detection, int image_width, int image_height,
                        const CalibrationSelectionOptions& options) {
  if (!(detection.score > options.min_hand_score)) return false;
  // The anchor box: the bounding box of the confidently detected keypoints.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  int n = 0;
  for (const Keypoint2D& k : detection.keypoints) {
    if (!(k.score >= 0.5) || !k.pixel.allFinite()) continue;
    lo = lo.cwiseMin(k.pixel);
    hi = hi.cwiseMax(k.pixel);
    ++n;
  }
  if (n < kNumHandKeypoints / 2) return false;
  for (int i : kPalmKeypoints) {
    if (!(detection.keypoints[i].score >= 0.5)) return false;
  }
  const Eigen::Vector2d centre(0.5 * (image_width - 1), 0.5 * (image_height - 1));
  const double diagonal = std::hypot(image_width, image_height);
  return (0.5 * (lo + hi) - centre).norm() <= options.max_centre_offset * diagonal;
}

namespace {

// One recorded frame's palm keypoints back-projected onto the frontal plane at the
// calibration distance (metres, centroid removed), and the world landmarks' relative
// depth rescaled to that metric spread (metres; zero without world landmarks).
struct CalibrationFrame {
  std::array<Eigen::Vector3d, 5> planar;
  std::array<double, 5> depth{};
};

CalibrationFrame BackProject(const PalmObservation& obs, const HandDetection& det,
                             double distance) {
  CalibrationFrame out;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector2d& n = obs.normalised[kPalmKeypoints[j]];
    out.planar[j] = Eigen::Vector3d(n.x(), n.y(), 1.0) * distance;
    centroid += out.planar[j] / 5.0;
  }
  for (auto& p : out.planar) p -= centroid;
  if (det.world) {
    // World landmarks are metric only up to the detector's idea of hand size: take
    // their relative depth, rescaled by the ratio of this frame's metric palm spread
    // (back-projected) to the world landmarks' spread in x and y.
    Eigen::Vector3d wc = Eigen::Vector3d::Zero();
    for (int i : kPalmKeypoints) wc += (*det.world)[i] / 5.0;
    double metric = 0.0, world = 0.0;
    for (int j = 0; j < 5; ++j) {
      metric += out.planar[j].head<2>().squaredNorm();
      world += ((*det.world)[kPalmKeypoints[j]] - wc).head<2>().squaredNorm();
    }
    const double scale = world > 0 ? std::sqrt(metric / world) : 1.0;
    for (int j = 0; j < 5; ++j) {
      out.depth[j] = scale * ((*det.world)[kPalmKeypoints[j]].z() - wc.z());
    }
  }
  return out;
}

// Camera frame (x right, y down, z forward) → the hand's own frame (hand_model.h) for
// a hand seen palm-on with the fingers up: x = image right, y distal = image up,
// z palmar = towards the camera. For a left hand that frame is itself mirrored, so
// the same mapping gives its layout in its own (left-hand) convention.
std::array<Eigen::Vector3d, 5> MeanLayout(
    const std::array<Eigen::Vector3d, 5>& planar_sum,
    const std::array<double, 5>& depth_sum, int frames, int depth_frames) {
  std::array<Eigen::Vector3d, 5> layout;
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d m = planar_sum[j] / frames;
    const double depth = depth_frames > 0 ? depth_sum[j] / depth_frames : 0.0;
    layout[j] = {m.x(), -m.y(), -depth};
  }
  return layout;
}

}  // namespace

PalmCalibration CalibratePalm(const std::vector<HandDetection>& sequence,
                              const Camera& camera, double distance,
                              const CalibrationSelectionOptions& options,
                              double detector_contraction_px) {
  options.Check();
  if (!(distance > 0) || !std::isfinite(distance)) {
    ThrowUsage("calibration distance must be a positive number of metres");
  }
  if (!std::isfinite(detector_contraction_px)) {
    ThrowUsage("the detector contraction must be a finite number of pixels");
  }
  // Sums over the recorded frames, as detected (raw) and with the detector's
  // contraction removed (debiased).
  std::array<Eigen::Vector3d, 5> raw_sum, debiased_sum;
  for (auto& s : raw_sum) s.setZero();
  for (auto& s : debiased_sum) s.setZero();
  std::array<double, 5> raw_depth{}, debiased_depth{};
  PalmCalibration cal;
  int depth_frames = 0;
  for (const HandDetection& det : sequence) {
    if (!IsCalibrationFrame(det, camera.width, camera.height, options)) continue;
    const PalmObservation obs = ObservePalm(det, camera);
    if (obs.NumUsablePalmKeypoints() < 5) continue;
    PalmObservation debiased = obs;
    RemoveDetectorBias(detector_contraction_px, &debiased);
    cal.side = det.side;
    const CalibrationFrame raw = BackProject(obs, det, distance);
    const CalibrationFrame deb = BackProject(debiased, det, distance);
    for (int j = 0; j < 5; ++j) {
      raw_sum[j] += raw.planar[j];
      debiased_sum[j] += deb.planar[j];
      raw_depth[j] += raw.depth[j];
      debiased_depth[j] += deb.depth[j];
    }
    if (det.world) ++depth_frames;
    ++cal.frames;
  }
  if (cal.frames == 0) {
    ThrowBadInput("hand pose calibration: no frame has a confident (> " +
                      std::to_string(options.min_hand_score) +
                      "), centred, fully detected palm",
                  {}, "hold the hand frontal in the middle of the image");
  }
  const auto raw_layout = MeanLayout(raw_sum, raw_depth, cal.frames, depth_frames);
  cal.layout = MeanLayout(debiased_sum, debiased_depth, cal.frames, depth_frames);
  const auto edge = [&](int a, int b) { return (raw_layout[a] - raw_layout[b]).norm(); };
  cal.triangle = {edge(1, 4), edge(0, 4), edge(0, 1)};  // σ, μ, η
  cal.distance = distance;
  cal.detector_contraction_px = detector_contraction_px;
  return cal;
}

VirtualHand CompensateVirtualHand(const PalmTriangle& px, const PalmTriangle& phys,
                                  const VirtualHandOptions& options) {
  const double l_max = std::max({phys.sigma, phys.mu, phys.eta});  // Eq. 15
  double e1, e2, e3;
  if (options.literal_eq15) {
    e1 = px.sigma * phys.sigma / l_max;
    e2 = px.mu * phys.mu / l_max;
    e3 = px.eta * phys.eta / l_max;
  } else {
    e1 = px.sigma * l_max / phys.sigma;
    e2 = px.mu * l_max / phys.mu;
    e3 = px.eta * l_max / phys.eta;
  }
  // Case 1 (Eq. 16-18): σ is the reference edge; case 2 (19-21): μ; case 3 (22-24): η.
  const int reference = e1 >= e2 && e1 >= e3 ? 0 : (e2 >= e3 ? 1 : 2);
  // The other two edges, in σ, μ, η order.
  const int a = reference == 0 ? 1 : 0;
  const int b = reference == 2 ? 1 : 2;
  constexpr std::array<double PalmTriangle::*, 3> kEdge = {
      &PalmTriangle::sigma, &PalmTriangle::mu, &PalmTriangle::eta};
  const auto ref = kEdge[reference];
  VirtualHand v;
  v.reference = reference + 1;
  v.edges.*ref = px.*ref;
  v.edges.*kEdge[a] = v.edges.*ref * phys.*kEdge[a] / phys.*ref;
  v.edges.*kEdge[b] = v.edges.*ref * phys.*kEdge[b] / phys.*ref;
  v.omega = phys.*ref * 0.5 *
            (v.edges.*kEdge[a] / px.*kEdge[a] + v.edges.*kEdge[b] / px.*kEdge[b]);
  const double ref_length = phys.*ref;
  const double non_ref = v.edges.*kEdge[a] + v.edges.*kEdge[b];
  const double w = non_ref / (v.edges.sigma + v.edges.mu + v.edges.eta);
  v.factor = 1.0 - w * (1.0 - ref_length / v.omega);
  return v;
}

}  // namespace hoikit
