// Evaluation of every ranging model on a labelled data set (e.g. `hoikit simulate
// hands-mono`): fit the SNN and learn the detector's size bias on the fit frames,
// calibrate each subject with Algorithm 1, range every test frame with model1-4 and
// hoikit, and compare with the truth (Eq. 25). The "limit" row is the MRE an efficient
// unbiased estimator would reach, from the Cramér-Rao bound of the palm pose given each
// frame's keypoint noise; it treats the detector's systematic bias as known (removable
// by calibration), so whatever bias a model leaves counts against it.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/ranging/detector_bias.h"
#include "hoikit/ranging/evaluation.h"
#include "hoikit/ranging/palm_pose.h"
#include "hoikit/ranging/triangle_ranging.h"

namespace hoikit {

struct LabelledFrame {
  HandDetection detection;
  double distance = 0.0;  // true lens-to-palm-centre distance, metres
  // Whose hand: test frames index RangingDataset::calibration; fit frames use it only
  // to tell hands apart (EstimateDetectorBias), -1 when unknown.
  int subject = -1;
  FrameCondition condition;
  // For the limit: the true palm keypoints the detector saw (occluded ones left out),
  // camera frame, metres; and the keypoint noise σ (pixels).
  std::vector<Eigen::Vector3d> visible_palm_in_cam;
  Eigen::Vector3d palm_in_cam = Eigen::Vector3d::Zero();
  double noise_px = 0.0;
};

struct RangingDataset {
  Camera camera;
  EulerIntrinsicZYX device;  // world_from_cam
  double calibration_distance = 0.0;
  std::vector<LabelledFrame> fit;
  std::vector<std::vector<HandDetection>> calibration;  // per subject
  std::vector<LabelledFrame> test;
};

struct RangingEvaluationOptions {
  ObservationOptions observation;
  PalmPoseOptions pose;
  PolynomialCvOptions snn;
  // Learn the detector's size bias from the fit frames for hoikit (detector_bias.h);
  // false ranges the raw detections.
  bool learn_detector_bias = true;
  DetectorBiasOptions detector_bias;
  void Check() const;
};

struct RangingEvaluation {
  MreTable table;              // models "model1".."model4", "hoikit", and "limit"
  PaperRangingParams paper;    // fitted SNN and fusion weights (no subject)
  DetectorBias detector_bias;  // learned on the fit frames (zero when not learned)
  std::vector<PalmCalibration> subjects;
  int test_frames = 0;
  // Frames without a distance per model and reason (RangeStatusName).
  std::map<std::string, std::map<std::string, int>> missing;
};

inline constexpr const char* kRangingModelNames[5] = {"model1", "model2", "model3",
                                                      "model4", "hoikit"};

RangingEvaluation EvaluateRanging(const RangingDataset& data,
                                  const RangingEvaluationOptions& options = {});

}  // namespace hoikit
