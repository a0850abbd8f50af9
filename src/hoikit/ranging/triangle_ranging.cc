#include "hoikit/ranging/triangle_ranging.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/hand/hand_model.h"

namespace hoikit {

std::optional<double> PalmSizePixels(const PalmObservation& obs) {
  const std::optional<PalmTriangle> t = PixelTriangle(obs);
  if (!t) return std::nullopt;
  return t->Mean();
}

double ForwardLongitudinal(double depth, const Eigen::Vector2d& image_offset,
                           const Eigen::Vector2d& focal_xy, const CameraAngles& angles) {
  // The palm at `depth` along the optical axis on the ray through `image_offset`, in
  // the world frame of paper_geometry.h (camera turned by beta about y after alpha
  // about x); its world z is the distance to the hand's frontal plane.
  const Eigen::Vector3d ray(image_offset.x() / focal_xy.x(),
                            image_offset.y() / focal_xy.y(), 1.0);
  const Eigen::Matrix3d world_from_cam =
      (Eigen::AngleAxisd(angles.beta, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(angles.alpha, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return depth * (world_from_cam * ray).z();
}

double FuseEstimates(double shallow, double deep, double confidence,
                     double shallow_rel_sigma, double deep_rel_sigma, double exponent) {
  const double ws = std::pow(std::clamp(confidence, 0.0, 1.0), exponent) /
                    (shallow_rel_sigma * shallow_rel_sigma);
  const double wd = 1.0 / (deep_rel_sigma * deep_rel_sigma);
  return (ws * shallow + wd * deep) / (ws + wd);
}

namespace {

// The triangle's smallest height over its longest edge (Heron's area): 0 for three
// collinear points, 0.87 for an equilateral triangle, about 0.6 for a frontal palm.
double TriangleFlatness(const PalmTriangle& t) {
  const double s = (t.sigma + t.mu + t.eta) / 2.0;
  const double area = std::sqrt(std::max(0.0, s * (s - t.sigma) * (s - t.mu) * (s - t.eta)));
  const double longest = std::max({t.sigma, t.mu, t.eta});
  return longest > 0.0 ? 2.0 * area / (longest * longest) : 0.0;
}

// Below this the image triangle is a palm seen within ~5 degrees of edge-on: its mean
// edge no longer measures the palm's size, and every model's distance would be wrong
// by tens of percent (35 % for a 90-degree tilt at 0.5 m), so no distance is given.
constexpr double kMinTriangleFlatness = 0.05;

}  // namespace

PaperRange RangePaperModel(PaperModel model, const PalmObservation& obs,
                           const PaperRangingParams& params) {
  PaperRange r;
  const std::optional<PalmTriangle> px = PixelTriangle(obs);
  if (!px) {
    r.status = obs.NumUsablePalmKeypoints() < 3 ? RangeStatus::kTooFewKeypoints
                                                : RangeStatus::kMissingTriangle;
    return r;
  }
  if (!(TriangleFlatness(*px) >= kMinTriangleFlatness)) {
    r.status = RangeStatus::kNoSolution;  // degenerate: the palm seen edge-on
    return r;
  }
  if (model == PaperModel::kModel4 && !params.subject) {
    r.status = RangeStatus::kNoCalibration;
    return r;
  }
  const double size_px = px->Mean();
  r.image_offset = obs.PalmImageOffset();

  // Model4 replaces the population's palm with the subject's (hand-size calibration).
  const PalmTriangle& palm =
      model == PaperModel::kModel4 ? params.subject->triangle : params.population;
  const double size_ratio = palm.Mean() / params.population.Mean();

  const double longitudinal = SimilarTriangleDistance(palm.Mean(), size_px, obs.focal);
  double deep_sigma = params.triangle_rel_sigma;
  if (model == PaperModel::kModel1 || model == PaperModel::kModel2) {
    r.deep = PitchCorrectedDistance(palm.Mean(), size_px, obs.focal, params.angles.alpha);
  } else {
    r.deep = CameraPoseRanging(ForwardLongitudinal(longitudinal, r.image_offset,
                                                   obs.focal_xy, params.angles),
                               r.image_offset, obs.focal_xy, params.angles)
                 .distance;
    deep_sigma = params.camera_pose_rel_sigma;
  }
  r.distance = r.deep;
  if (model != PaperModel::kModel1) {
    const std::optional<double> s =
        params.snn ? params.snn->Predict(size_px) : std::optional<double>();
    if (s && *s > 0) {
      // The SNN was fitted on population hands: a hand k times larger is k times
      // farther at the same pixel size.
      r.shallow = *s * size_ratio;
      const double confidence =
          (obs.score[kWrist] + obs.score[kIndexMcp] + obs.score[kPinkyMcp]) / 3.0;
      r.distance = FuseEstimates(r.shallow, r.deep, confidence, params.snn_rel_sigma,
                                 deep_sigma, params.confidence_exponent);
    } else {
      r.snn_refused = true;
    }
  }
  if (model == PaperModel::kModel4) {
    const VirtualHand v =
        CompensateVirtualHand(*px, params.subject->triangle, params.virtual_hand);
    r.virtual_reference = v.reference;
    r.distance *= v.factor;
  }
  r.status = RangeStatus::kOk;
  return r;
}

PalmTriangle AveragePalmTriangle() {
  const auto p =
      HandKeypointsInHand(AverageHandShape(), HandArticulation{}, HandSide::kRight);
  return {(p[kIndexMcp] - p[kPinkyMcp]).norm(), (p[kWrist] - p[kPinkyMcp]).norm(),
          (p[kWrist] - p[kIndexMcp]).norm()};
}

PaperRangingParams FitPaperRanging(const std::vector<PalmObservation>& frames,
                                   const std::vector<double>& distances,
                                   const CameraAngles& angles,
                                   const PalmTriangle& population,
                                   const PolynomialCvOptions& cv) {
  if (frames.size() != distances.size()) {
    ThrowBadInput("SNN fit: " + std::to_string(frames.size()) + " frames but " +
                  std::to_string(distances.size()) + " distances");
  }
  std::vector<double> x, y;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::optional<double> s = PalmSizePixels(frames[i]);
    if (!s || !(distances[i] > 0)) continue;
    x.push_back(*s);
    y.push_back(distances[i]);
    used.push_back(i);
  }
  PaperRangingParams params;
  params.population = population;
  params.angles = angles;
  params.snn = FitPolynomialCv(x, y, cv);
  double snn = 0, tri = 0, cpr = 0;
  for (std::size_t k = 0; k < used.size(); ++k) {
    const PalmObservation& obs = frames[used[k]];
    const double d = y[k];
    snn += std::pow(params.snn->Evaluate(x[k]) / d - 1.0, 2);
    tri += std::pow(
        PitchCorrectedDistance(population.Mean(), x[k], obs.focal, angles.alpha) / d -
            1.0,
        2);
    const double longitudinal =
        SimilarTriangleDistance(population.Mean(), x[k], obs.focal);
    const Eigen::Vector2d offset = obs.PalmImageOffset();
    cpr += std::pow(
        CameraPoseRanging(ForwardLongitudinal(longitudinal, offset, obs.focal_xy, angles),
                          offset, obs.focal_xy, angles)
                    .distance /
                d -
            1.0,
        2);
  }
  const double m = static_cast<double>(used.size());
  params.snn_rel_sigma = std::max(1e-4, std::sqrt(snn / m));
  params.triangle_rel_sigma = std::max(1e-4, std::sqrt(tri / m));
  params.camera_pose_rel_sigma = std::max(1e-4, std::sqrt(cpr / m));
  return params;
}

}  // namespace hoikit
