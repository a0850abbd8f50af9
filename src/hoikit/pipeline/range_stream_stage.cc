#include "hoikit/pipeline/range_stream_stage.h"

#include <fmt/format.h>

#include "hoikit/core/check.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/pipeline/frame_ranger.h"

namespace hoikit {

std::string RangeStreamOptions::ModelName() const {
  return paper_model == 0 ? "hoikit" : "model" + std::to_string(paper_model);
}

void RangeStreamOptions::Check() const {
  HOIKIT_CHECK_OPTION(RangeStreamOptions, paper_model,
                      paper_model >= 0 && paper_model <= 4);
  touch.Check();
  filter.Check();
}

std::string RangeStreamSummary::BriefReport() const {
  return fmt::format("Range stream: {} frames, {} with a distance, {} lines skipped.",
                     frames, ranged, skipped);
}

RangeStreamSummary RangeKeypointStream(const std::filesystem::path& camera_yaml,
                                       const std::string& keypoints,
                                       const std::filesystem::path& calibration,
                                       const RangeStreamOptions& options,
                                       const RangeStreamCallbacks& callbacks) {
  options.Check();
  const Camera camera = ReadIntrinsicsYaml(camera_yaml).camera;
  RangingCalibrationFile cal;
  if (!calibration.empty()) cal = ReadRangingCalibration(calibration);
  FrameRanger ranger(camera, cal, options);
  KeypointStream reader(keypoints);
  RangeStreamSummary summary;
  while (true) {
    std::optional<KeypointFrame> frame;
    try {
      frame = reader.Next();
    } catch (const Error& e) {
      if (callbacks.on_skipped_line) callbacks.on_skipped_line(e);
      ++summary.skipped;
      continue;
    }
    if (!frame) break;
    ++summary.frames;
    const RangedFrame out = ranger.Range(*frame);
    summary.ranged += out.distance.has_value();
    if (callbacks.on_frame) callbacks.on_frame(out);
  }
  return summary;
}

}  // namespace hoikit
