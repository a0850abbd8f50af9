// The eval fields stage (`hoikit eval fields`): interaction-field errors (seed 003 §A,
// ARCTIC's metrics) of predicted against true fields (io/benchmarks/fields_file.h):
// per field the mean distance error over the frames (metrics/interaction.h) and the
// acceleration error of the distances (metrics/accel_error.h). A frame whose predicted
// field is empty or not finite is counted as failed and masked.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "hoikit/metrics/accel_error.h"

namespace hoikit {

struct EvalFieldsOptions {
  double fps = 30.0;  // frame rate of the acceleration error (m/s^2)

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct FieldErrors {
  double error_sum = 0.0;   // sum of the per-frame mean distance errors, metres
  int frames = 0;           // frames evaluated
  std::vector<int> failed;  // frame numbers of failed frames
  AccelErrorSummary accel;  // m/s^2

  // Mean distance error in metres; NaN without frames.
  double MeanDistanceError() const;
};

struct EvalFieldsSummary {
  std::size_t frames = 0;
  double fps = 0.0;
  std::map<std::string, FieldErrors> fields;  // by name ("rt", "tr", ...)

  // One paragraph: frames, frame rate, and each field's MDE and acceleration error.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kBadInput) when the files differ in frames, a field is missing
// or has another length in the prediction, or a true field is not finite.
// `on_failed_frame(field, frame)` sees the failed frames of each field once the field
// is evaluated (before the next field is checked).
EvalFieldsSummary EvaluateFieldFiles(
    const std::filesystem::path& pred, const std::filesystem::path& gt,
    const EvalFieldsOptions& options,
    const std::function<void(const std::string&, int)>& on_failed_frame = {});

}  // namespace hoikit
