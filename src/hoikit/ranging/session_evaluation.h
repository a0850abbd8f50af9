// Evaluation of every ranging model on a labelled data set (e.g. `hoikit simulate
// hands-mono`): fit the SNN and learn the detector's size bias on the fit frames,
// calibrate each subject with Algorithm 1, range every test frame with model1-4 and
// hoikit, and compare with the truth (Eq. 25). The limit (ranging_bound.h: what it
// assumes) is scored per model on exactly the frames that model ranged
// (bound_comparison.h); the "limit" row of the MRE table is the limit on hoikit's frames.
//
// hoikit's detector-bias correction per environment (detector_bias.h, online_bias.h):
// from the labelled fit frames of that environment when there are enough, else from
// the environment's test stream itself without its truth (the online estimate). The
// subjects' palms are calibrated with the contraction of their calibration sequences'
// environment (indoor).
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/ranging/bound_comparison.h"
#include "hoikit/ranging/detector_bias.h"
#include "hoikit/ranging/evaluation.h"
#include "hoikit/ranging/information_bound.h"
#include "hoikit/ranging/online_bias.h"
#include "hoikit/ranging/palm_pose.h"
#include "hoikit/ranging/ranging_bound.h"
#include "hoikit/ranging/triangle_ranging.h"

namespace hoikit {

struct LabelledFrame {
  HandDetection detection;
  double distance = 0.0;  // true lens-to-palm-centre distance, metres
  // Whose hand: test frames index RangingDataset::calibration; fit frames use it only
  // to tell hands apart (EstimateDetectorBias), -1 when unknown.
  int subject = -1;
  FrameCondition condition;
  double t = 0.0;  // the stream's timestamp, seconds (the online bias estimate's windows)
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();  // truth, metres
  // For the limit: the true palm and the noise the detector applied (ranging_bound.h).
  PalmBoundFrame bound;
};

struct RangingDataset {
  Camera camera;
  EulerIntrinsicZYX device;  // world_from_cam
  double calibration_distance = 0.0;
  Environment calibration_environment = Environment::kIndoor;  // of the sequences below
  std::vector<LabelledFrame> fit;
  std::vector<std::vector<HandDetection>> calibration;  // per subject
  // Per subject, the calibration frames' truth and noise (information_bound.h); may be
  // empty (then the information-matched limit has no palm-scale term).
  std::vector<std::vector<PalmBoundFrame>> calibration_bound;
  std::vector<LabelledFrame> test;
};

// Where hoikit's detector-bias correction comes from.
enum class DetectorBiasSource {
  kNone,          // the raw detections
  kFitFrames,     // one estimate from all fit frames, applied in every environment
  kPerCondition,  // per environment: its fit frames, else online from its test stream
  kOnline,        // per environment from its test stream only (no fit frames used)
};
std::string_view DetectorBiasSourceName(DetectorBiasSource source);  // "per_condition"

// How one environment's correction was obtained.
struct ConditionBias {
  DetectorBias bias;
  std::string source;  // "fit", "online" or "none" (too few frames for either)
  std::string note;    // why "none", else empty
};

struct RangingEvaluationOptions {
  ObservationOptions observation;
  PalmPoseOptions pose;
  PolynomialCvOptions snn;
  DetectorBiasSource detector_bias_source = DetectorBiasSource::kPerCondition;
  DetectorBiasOptions detector_bias;
  OnlineBiasOptions online_bias;
  void Check() const;
};

struct RangingEvaluation {
  MreTable table;            // models "model1".."model4", "hoikit", and "limit"
  PaperRangingParams paper;  // fitted SNN and fusion weights (no subject)
  // The calibration environment's correction (zero when none).
  DetectorBias detector_bias;
  std::map<std::string, ConditionBias> bias_by_environment;  // "indoor", "outdoor"
  // Every model against the limit on its own frames; BoundTable keys. `bounds`: the
  // oracle limit (ranging_bound.h); `info_bounds`: the information-matched limit
  // (information_bound.h) on the same frames, the one the targets are read against.
  BoundTable bounds;
  BoundTable info_bounds;
  // Its terms: per subject the calibrated palm scale's relative σ, per environment
  // the contraction estimate's σ (pixels; 0 without an estimate).
  std::vector<double> scale_rel_std;
  std::map<std::string, double> contraction_std_px;
  std::vector<PalmCalibration> subjects;
  int test_frames = 0;
  // Frames without a distance per model and reason (RangeStatusName).
  std::map<std::string, std::map<std::string, int>> missing;
  // Test frames whose hand shows at least 4 palm keypoints with a usable score, and
  // how many of them each model ranged.
  int frames_with_4_palm = 0;
  std::map<std::string, int> ranged_with_4_palm;
};

inline constexpr const char* kRangingModelNames[5] = {"model1", "model2", "model3",
                                                      "model4", "hoikit"};

RangingEvaluation EvaluateRanging(const RangingDataset& data,
                                  const RangingEvaluationOptions& options = {});

}  // namespace hoikit
