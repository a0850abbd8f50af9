// The hands import stage (`hoikit hands import`): one camera's 2D hand keypoints from
// MediaPipe, OpenPose or COCO-WholeBody / MMPose (io/hands/keypoint_import.h) ->
// hoikit's keypoint JSON lines (io/hands/keypoints_jsonl.h), with each frame's time
// from a timestamps CSV (frame,timestamp; io/hands/sync_files.h) or a frame rate.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/io/hands/keypoint_import.h"

namespace hoikit {

struct HandsImportOptions {
  KeypointFormat format = KeypointFormat::kMediaPipe;
  // The format as the user named it ("mmpose" and "coco-wholebody" read alike), for
  // the summary.
  std::string format_name = "mediapipe";
  // Camera name, image size (0 = from the rig, when given), handedness swap, side.
  KeypointImportOptions import;
  // A rig YAML: the camera must be in it; fills an image size left 0. Empty: none.
  std::filesystem::path rig;
  // CSV frame,timestamp giving every frame its "t" (seconds). Empty: none.
  std::filesystem::path timestamps;
  // > 0 (and no timestamps): "t" = frame / fps, seconds.
  double fps = 0.0;

  // Throws hoikit::Error (kUsage) for a negative image size or frame rate.
  void Check() const;
};

struct HandsImportSummary {
  std::string format_name;  // HandsImportOptions::format_name
  std::string camera;
  int frames = 0;
  int hands = 0;
  std::vector<LineIssue> skipped;   // records that could not be read
  int keypoints_outside_image = 0;  // kept as not detected
  bool has_time = false;            // the frames written carry "t"
  std::filesystem::path out;

  // One paragraph: frames, hands, skipped records, keypoints outside the image, times.
  std::string BriefReport() const;
};

// Reads `input` (a JSON / JSON-lines file or a folder of .json), converts, writes
// `out`. Throws hoikit::Error (kBadInput) when the rig lacks the camera or a frame has
// no timestamp.
// `on_skipped_record` sees each record that could not be read, before the output is
// written (they are also listed in the summary).
HandsImportSummary ImportHandKeypoints(
    const std::filesystem::path& input, const std::filesystem::path& out,
    const HandsImportOptions& options,
    const std::function<void(const LineIssue&)>& on_skipped_record = {});

}  // namespace hoikit
