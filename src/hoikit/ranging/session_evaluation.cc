#include "hoikit/ranging/session_evaluation.h"

#include <algorithm>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/ranging_bound.h"

namespace hoikit {
namespace {

constexpr Environment kEnvironments[2] = {Environment::kIndoor, Environment::kOutdoor};

std::string EnvironmentKey(Environment e) {
  return e == Environment::kIndoor ? "indoor" : "outdoor";
}

// The fit frames' estimate (hands told apart when every frame is labelled); throws
// as EstimateDetectorBias does.
DetectorBias FitBias(const std::vector<PalmObservation>& obs,
                     const std::vector<const LabelledFrame*>& frames,
                     const DetectorBiasOptions& options) {
  std::vector<double> d;
  std::vector<int> hand;
  for (const LabelledFrame* f : frames) {
    d.push_back(f->distance);
    hand.push_back(f->subject);
  }
  const bool labelled =
      std::all_of(hand.begin(), hand.end(), [](int h) { return h >= 0; });
  return EstimateDetectorBias(obs, d, labelled ? hand : std::vector<int>{}, options);
}

// hoikit's correction per environment (see the header).
std::map<std::string, ConditionBias> LearnBiases(
    const RangingDataset& data, const RangingEvaluationOptions& options) {
  std::map<std::string, ConditionBias> out;
  const auto observe = [&](const LabelledFrame& f) {
    return ObservePalm(f.detection, data.camera, options.observation);
  };
  if (options.detector_bias_source == DetectorBiasSource::kNone) {
    for (Environment e : kEnvironments)
      out[EnvironmentKey(e)] = {{}, "none", "not asked"};
    return out;
  }
  if (options.detector_bias_source == DetectorBiasSource::kFitFrames) {
    std::vector<PalmObservation> obs;
    std::vector<const LabelledFrame*> frames;
    for (const LabelledFrame& f : data.fit) {
      obs.push_back(observe(f));
      frames.push_back(&f);
    }
    const DetectorBias b = FitBias(obs, frames, options.detector_bias);
    for (Environment e : kEnvironments) out[EnvironmentKey(e)] = {b, "fit", ""};
    return out;
  }
  for (Environment e : kEnvironments) {
    ConditionBias& c = out[EnvironmentKey(e)];
    c.source = "none";
    if (options.detector_bias_source == DetectorBiasSource::kPerCondition) {
      std::vector<PalmObservation> obs;
      std::vector<const LabelledFrame*> frames;
      for (const LabelledFrame& f : data.fit) {
        if (f.condition.environment != e) continue;
        obs.push_back(observe(f));
        frames.push_back(&f);
      }
      if (static_cast<int>(frames.size()) >= options.detector_bias.min_frames) {
        try {
          c.bias = FitBias(obs, frames, options.detector_bias);
          c.source = "fit";
          continue;
        } catch (const Error& err) {
          c.note = err.what();
        }
      }
    }
    std::vector<PalmObservation> obs;
    std::vector<double> t;
    for (const LabelledFrame& f : data.test) {
      if (f.condition.environment != e) continue;
      obs.push_back(observe(f));
      t.push_back(f.t);
    }
    if (obs.empty()) {
      c.note = "no frames";
      continue;
    }
    try {
      c.bias = EstimateDetectorBiasOnline(obs, t, options.online_bias);
      c.source = "online";
      c.note.clear();
    } catch (const Error& err) {
      c.note = err.what();
    }
  }
  return out;
}

// The oracle's relative distance deviation of a frame, 0 when singular.
double OracleRelStd(const LabelledFrame& f, const Camera& camera) {
  const auto sd = DistanceCrbStd(f.bound, camera);
  return sd ? *sd / f.bound.Centre().norm() : 0.0;
}

// The CRB (pixels) of the contraction estimate `c` of environment `e` from the frames it
// was estimated from (information_bound.h item 2); 0 without an estimate.
double ContractionStd(const RangingDataset& data, Environment e, const ConditionBias& c,
                      DetectorBiasSource mode) {
  std::vector<ContractionSample> samples;
  if (c.source == "fit") {
    bool labelled = true;
    for (const LabelledFrame& f : data.fit) labelled = labelled && f.subject >= 0;
    for (const LabelledFrame& f : data.fit) {
      if (mode != DetectorBiasSource::kFitFrames && f.condition.environment != e) continue;
      samples.push_back({ContractionResponse(f.bound, data.camera),
                         OracleRelStd(f, data.camera), labelled ? f.subject : 0});
    }
  } else if (c.source == "online") {
    // Groups: the true constant-distance runs (subject × distance × occlusion).
    for (const LabelledFrame& f : data.test) {
      if (f.condition.environment != e) continue;
      const int group = (f.subject * 1000 + f.condition.distance_cm) * 2 +
                        (f.condition.occluded ? 1 : 0);
      samples.push_back(
          {ContractionResponse(f.bound, data.camera), OracleRelStd(f, data.camera), group});
    }
  } else {
    return 0.0;
  }
  return ContractionCrb(samples).value_or(0.0);
}

}  // namespace

std::string_view DetectorBiasSourceName(DetectorBiasSource source) {
  switch (source) {
    case DetectorBiasSource::kNone:
      return "none";
    case DetectorBiasSource::kFitFrames:
      return "fit_frames";
    case DetectorBiasSource::kPerCondition:
      return "per_condition";
    case DetectorBiasSource::kOnline:
      return "online";
  }
  return "none";
}

void RangingEvaluationOptions::Check() const {
  observation.Check();
  pose.Check();
  snn.Check();
  detector_bias.Check();
  online_bias.Check();
}

RangingEvaluation EvaluateRanging(const RangingDataset& data,
                                  const RangingEvaluationOptions& options) {
  options.Check();
  RangingEvaluation out;
  const CameraAngles angles = CameraAnglesFromDevice(data.device);
  std::vector<PalmObservation> fit_obs;
  std::vector<double> fit_d;
  for (const LabelledFrame& f : data.fit) {
    fit_obs.push_back(ObservePalm(f.detection, data.camera, options.observation));
    fit_d.push_back(f.distance);
  }
  out.paper = FitPaperRanging(fit_obs, fit_d, angles, AveragePalmTriangle(), options.snn);
  out.bias_by_environment = LearnBiases(data, options);
  out.detector_bias =
      out.bias_by_environment.at(EnvironmentKey(data.calibration_environment)).bias;
  const std::string& calibration_source =
      out.bias_by_environment.at(EnvironmentKey(data.calibration_environment)).source;
  for (const auto& sequence : data.calibration) {
    out.subjects.push_back(CalibratePalm(sequence, data.camera, data.calibration_distance,
                                         {}, out.detector_bias.contraction_px));
    out.subjects.back().detector_bias_source = calibration_source;
  }

  // The information-matched limit's terms (information_bound.h).
  for (Environment e : kEnvironments) {
    const std::string key = EnvironmentKey(e);
    out.contraction_std_px[key] = ContractionStd(data, e, out.bias_by_environment.at(key),
                                                 options.detector_bias_source);
  }
  std::vector<double> calibration_response;
  for (const auto& frames : data.calibration_bound) {
    out.scale_rel_std.push_back(CalibrationScaleCrb(frames, data.camera).value_or(0.0));
    double sum = 0.0;
    for (const PalmBoundFrame& f : frames) sum += ContractionResponse(f, data.camera);
    calibration_response.push_back(frames.empty() ? 0.0 : sum / frames.size());
  }
  const std::string calibration_key = EnvironmentKey(data.calibration_environment);
  const bool one_estimate =
      options.detector_bias_source == DetectorBiasSource::kFitFrames;

  struct Row {
    std::array<std::optional<double>, 5> d;
    std::array<RangeStatus, 5> status;
    std::optional<double> limit;
    std::optional<double> info_limit;
    int palm_keypoints = 0;
  };
  std::vector<Row> rows(data.test.size());
  ParallelFor(0, data.test.size(), [&](std::size_t i) {
    const LabelledFrame& f = data.test[i];
    const PalmObservation obs =
        ObservePalm(f.detection, data.camera, options.observation);
    std::optional<PalmCalibration> subject;
    if (f.subject >= 0 && f.subject < static_cast<int>(out.subjects.size())) {
      subject = out.subjects[f.subject];
    }
    PaperRangingParams params = out.paper;
    if (subject) params.subject = *subject;
    Row& row = rows[i];
    row.palm_keypoints = obs.NumUsablePalmKeypoints();
    for (int m = 0; m < 4; ++m) {
      const PaperRange r = RangePaperModel(static_cast<PaperModel>(m + 1), obs, params);
      row.status[m] = r.status;
      if (r.status == RangeStatus::kOk) row.d[m] = r.distance;
    }
    // The layout was calibrated with the calibration environment's contraction
    // removed; the frame gets its own environment's.
    if (subject) {
      subject->detector_contraction_px =
          out.bias_by_environment.at(EnvironmentKey(f.condition.environment))
              .bias.contraction_px;
    }
    const HoikitRange h = RangeHoikit(obs, subject ? &*subject : nullptr, options.pose);
    row.status[4] = h.status;
    if (h.status == RangeStatus::kOk) row.d[4] = h.distance;
    if (const auto sd = DistanceCrbStd(f.bound, data.camera)) {
      const double d = f.bound.Centre().norm();
      row.limit = ExpectedRelativeError(*sd, d);
      FrameInformation info;
      const std::string key = EnvironmentKey(f.condition.environment);
      if (f.subject >= 0 && f.subject < static_cast<int>(out.scale_rel_std.size())) {
        info.scale_rel_std = out.scale_rel_std[f.subject];
        info.calibration_response = calibration_response[f.subject];
      }
      info.calibration_contraction_std = out.contraction_std_px.at(calibration_key);
      info.frame_contraction_std = out.contraction_std_px.at(key);
      info.shared_contraction = one_estimate || key == calibration_key;
      row.info_limit = ExpectedRelativeError(
          InformationMatchedStd(*sd, d, ContractionResponse(f.bound, data.camera), info),
          d);
    }
  });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LabelledFrame& f = data.test[i];
    const bool four = rows[i].palm_keypoints >= 4;
    out.frames_with_4_palm += four ? 1 : 0;
    for (int m = 0; m < 5; ++m) {
      const std::string name = kRangingModelNames[m];
      if (rows[i].d[m]) {
        out.table.AddEstimate(name, f.condition, *rows[i].d[m], f.distance);
        const double rel = std::abs(*rows[i].d[m] - f.distance) / f.distance;
        out.bounds.Add(name, f.condition, rel, rows[i].limit);
        out.info_bounds.Add(name, f.condition, rel, rows[i].info_limit);
        if (four) ++out.ranged_with_4_palm[name];
      } else {
        out.table.AddMissing(name, f.condition);
        ++out.missing[name][std::string(RangeStatusName(rows[i].status[m]))];
      }
    }
    // The MRE table's limit row: on hoikit's frames.
    if (rows[i].limit && rows[i].d[4]) {
      out.table.AddExpected("limit", f.condition, *rows[i].limit);
    } else {
      out.table.AddMissing("limit", f.condition);
    }
  }
  out.test_frames = static_cast<int>(data.test.size());
  return out;
}

}  // namespace hoikit
