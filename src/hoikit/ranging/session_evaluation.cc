#include "hoikit/ranging/session_evaluation.h"

#include <algorithm>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/ranging_bound.h"

namespace hoikit {

void RangingEvaluationOptions::Check() const {
  observation.Check();
  pose.Check();
  snn.Check();
  detector_bias.Check();
}

RangingEvaluation EvaluateRanging(const RangingDataset& data,
                                  const RangingEvaluationOptions& options) {
  options.Check();
  RangingEvaluation out;
  const CameraAngles angles = CameraAnglesFromDevice(data.device);
  std::vector<PalmObservation> fit_obs;
  std::vector<double> fit_d;
  std::vector<int> fit_hand;
  for (const LabelledFrame& f : data.fit) {
    fit_obs.push_back(ObservePalm(f.detection, data.camera, options.observation));
    fit_d.push_back(f.distance);
    fit_hand.push_back(f.subject);
  }
  out.paper = FitPaperRanging(fit_obs, fit_d, angles, AveragePalmTriangle(), options.snn);
  if (options.learn_detector_bias) {
    // Unlabelled hands (subject -1, e.g. sessions written before the fit hands had
    // ids): one population.
    const bool labelled =
        std::all_of(fit_hand.begin(), fit_hand.end(), [](int h) { return h >= 0; });
    out.detector_bias = EstimateDetectorBias(
        fit_obs, fit_d, labelled ? fit_hand : std::vector<int>{}, options.detector_bias);
  }
  for (const auto& sequence : data.calibration) {
    out.subjects.push_back(CalibratePalm(sequence, data.camera, data.calibration_distance,
                                         {}, out.detector_bias.contraction_px));
  }

  struct Row {
    std::array<std::optional<double>, 5> d;
    std::array<RangeStatus, 5> status;
    std::optional<double> limit;
  };
  std::vector<Row> rows(data.test.size());
  ParallelFor(0, data.test.size(), [&](std::size_t i) {
    const LabelledFrame& f = data.test[i];
    const PalmObservation obs =
        ObservePalm(f.detection, data.camera, options.observation);
    const PalmCalibration* subject =
        f.subject >= 0 && f.subject < static_cast<int>(out.subjects.size())
            ? &out.subjects[f.subject]
            : nullptr;
    PaperRangingParams params = out.paper;
    if (subject != nullptr) params.subject = *subject;
    Row& row = rows[i];
    for (int m = 0; m < 4; ++m) {
      const PaperRange r = RangePaperModel(static_cast<PaperModel>(m + 1), obs, params);
      row.status[m] = r.status;
      if (r.status == RangeStatus::kOk) row.d[m] = r.distance;
    }
    const HoikitRange h = RangeHoikit(obs, subject, options.pose);
    row.status[4] = h.status;
    if (h.status == RangeStatus::kOk) row.d[4] = h.distance;
    const auto sd = DistanceCrbStd(f.visible_palm_in_cam, f.palm_in_cam, f.noise_px,
                                   Eigen::Vector2d(data.camera.fx(), data.camera.fy()));
    if (sd) row.limit = ExpectedRelativeError(*sd, f.palm_in_cam.norm());
  });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LabelledFrame& f = data.test[i];
    for (int m = 0; m < 5; ++m) {
      if (rows[i].d[m]) {
        out.table.AddEstimate(kRangingModelNames[m], f.condition, *rows[i].d[m],
                              f.distance);
      } else {
        out.table.AddMissing(kRangingModelNames[m], f.condition);
        ++out.missing[kRangingModelNames[m]]
                     [std::string(RangeStatusName(rows[i].status[m]))];
      }
    }
    if (rows[i].limit) {
      out.table.AddExpected("limit", f.condition, *rows[i].limit);
    } else {
      out.table.AddMissing("limit", f.condition);
    }
  }
  out.test_frames = static_cast<int>(data.test.size());
  return out;
}

}  // namespace hoikit
