#include "hoikit/pipeline/hands_import_stage.h"

#include <fmt/format.h>

#include <map>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/sync_files.h"

namespace hoikit {

void HandsImportOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandsImportOptions, import.image_width, import.image_width >= 0);
  HOIKIT_CHECK_OPTION(HandsImportOptions, import.image_height, import.image_height >= 0);
  HOIKIT_CHECK_OPTION(HandsImportOptions, fps, fps >= 0.0);
}

std::string HandsImportSummary::BriefReport() const {
  return fmt::format(
      "Hands import ({}): camera {}, {} frames, {} hands, {} records skipped, {} "
      "keypoints outside the image kept as not detected, {} -> {}.",
      format_name, camera, frames, hands, skipped.size(), keypoints_outside_image,
      has_time ? "with times" : "without times", out.string());
}

HandsImportSummary ImportHandKeypoints(
    const std::filesystem::path& input, const std::filesystem::path& out,
    const HandsImportOptions& options,
    const std::function<void(const LineIssue&)>& on_skipped_record) {
  options.Check();
  KeypointImportOptions import = options.import;
  if (!options.rig.empty()) {
    const RigFile rig = ReadRigYaml(options.rig);
    const RigCamera* camera = rig.rig.Find(import.camera);
    if (camera == nullptr) {
      ThrowBadInput("the rig has no camera '" + import.camera + "'",
                    {options.rig.string()},
                    "give --camera with one of the rig's camera names");
    }
    if (import.image_width == 0) import.image_width = camera->camera.width;
    if (import.image_height == 0) import.image_height = camera->camera.height;
  }
  const JsonDocuments documents = ReadJsonDocuments(input);
  KeypointImport result = ImportKeypoints(documents, options.format, import);
  bool has_time = result.has_time;
  long untimed = 0;
  if (!options.timestamps.empty()) {
    const FrameTimes times = ReadTimestampsCsv(options.timestamps, import.camera);
    std::map<std::int64_t, double> by_frame;
    for (std::size_t i = 0; i < times.t.size(); ++i)
      by_frame[times.frames[i]] = times.t[i];
    for (KeypointFrame& frame : result.frames) {
      const auto it = by_frame.find(frame.frame);
      if (it == by_frame.end()) {
        ++untimed;
        continue;
      }
      frame.t = it->second;
    }
    has_time = true;
  } else if (options.fps > 0.0) {
    for (KeypointFrame& frame : result.frames) frame.t = frame.frame / options.fps;
    has_time = true;
  }
  if (untimed > 0) {
    ThrowBadInput(std::to_string(untimed) + " frames have no timestamp",
                  {options.timestamps.string()},
                  "the timestamps file must list every frame of the keypoints");
  }
  if (on_skipped_record) {
    for (const LineIssue& issue : result.skipped) on_skipped_record(issue);
  }
  WriteKeypointsJsonl(out, result.frames, has_time);
  HandsImportSummary summary;
  summary.format_name = options.format_name;
  summary.camera = import.camera;
  summary.frames = static_cast<int>(result.frames.size());
  summary.hands = result.num_hands;
  summary.skipped = std::move(result.skipped);
  summary.keypoints_outside_image = result.num_outside_image;
  summary.has_time = has_time;
  summary.out = out;
  return summary;
}

}  // namespace hoikit
