#include "hoikit/pipeline/range_calibrate_stage.h"

#include <fmt/format.h>

#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/ranging/fit_files.h"
#include "hoikit/ranging/triangle_geometry.h"
#include "hoikit/ranging/triangle_ranging.h"

namespace hoikit {

void RangeCalibrateOptions::Check() const {
  HOIKIT_CHECK_OPTION(RangeCalibrateOptions, distance_m, distance_m > 0.0);
}

std::string RangeCalibrateSummary::BriefReport() const {
  if (!calibration.subject) return "Range calibrate: no subject -> " + out.string() + ".";
  const PalmCalibration& s = *calibration.subject;
  std::string text = fmt::format(
      "Range calibrate: {} hand from {} frames at {:.3f} m, sigma (5-17) {:.1f} mm, mu "
      "(0-17) {:.1f} mm, eta (0-5) {:.1f} mm",
      HandSideName(s.side), s.frames, s.distance, 1e3 * s.triangle.sigma,
      1e3 * s.triangle.mu, 1e3 * s.triangle.eta);
  if (calibration.paper && calibration.paper->snn) {
    text += fmt::format(
        "; SNN degree {}, detector contraction {:.2f} +- {:.2f} px ({} frames, {} "
        "hands)",
        calibration.paper->snn->degree, detector_bias.contraction_px,
        detector_bias.std_error_px, detector_bias.frames, detector_bias.hands);
  } else {
    text += "; no fit frames: detector size bias not corrected";
  }
  return text + " -> " + out.string() + ".";
}

RangeCalibrateSummary CalibrateRanging(const RangeCalibratePaths& paths,
                                       const RangeCalibrateOptions& options) {
  options.Check();
  const Camera camera = ReadIntrinsicsYaml(paths.camera).camera;
  if (paths.fit_keypoints.empty() != paths.fit_truth.empty()) {
    ThrowUsage("--fit-keypoints and --fit-truth go together");
  }
  RangeCalibrateSummary summary;
  RangingCalibrationFile& file = summary.calibration;
  if (!paths.fit_keypoints.empty()) {
    const std::vector<HandDetection> hands = ReadFirstHandPerLine(paths.fit_keypoints);
    const RangingFitTruth truth = ReadRangingFitTruth(paths.fit_truth);
    if (hands.size() != truth.distance.size()) {
      ThrowBadInput("has " + std::to_string(truth.distance.size()) + " distances for " +
                        std::to_string(hands.size()) + " keypoint lines",
                    {paths.fit_truth.string()});
    }
    std::vector<PalmObservation> obs;
    for (const HandDetection& h : hands) obs.push_back(ObservePalm(h, camera));
    file.paper =
        FitPaperRanging(obs, truth.distance, CameraAnglesFromDevice(options.device),
                        AveragePalmTriangle());
    // hoikit's correction of the detector's size bias (detector_bias.h).
    summary.detector_bias = EstimateDetectorBias(obs, truth.distance, truth.hand);
  }
  file.subject =
      CalibratePalm(ReadFirstHandPerLine(paths.keypoints), camera, options.distance_m, {},
                    summary.detector_bias.contraction_px);
  file.subject->detector_bias_source = file.paper ? "fit" : "none";
  WriteRangingCalibration(paths.out, file);
  summary.out = paths.out;
  return summary;
}

}  // namespace hoikit
