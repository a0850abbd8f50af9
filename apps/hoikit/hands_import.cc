// hoikit hands import: 2D hand keypoints from MediaPipe, OpenPose or COCO-WholeBody /
// MMPose into hoikit's keypoint JSON lines, one camera at a time.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/io/hands/keypoint_import.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;

struct ImportArgs {
  std::string format, input, camera, out, rig, timestamps, side;
  int width = 0, height = 0;
  double fps = 0.0;
  bool swap_handedness = false, json = false;
};

int Import(const ImportArgs& args) {
  KeypointFormat format;
  if (!ParseKeypointFormat(args.format, &format)) {
    ThrowUsage("--format " + args.format + " is unknown",
               "use mediapipe, openpose, coco-wholebody or mmpose");
  }
  KeypointImportOptions options;
  options.camera = args.camera;
  options.image_width = args.width;
  options.image_height = args.height;
  options.swap_handedness = args.swap_handedness;
  if (!args.side.empty()) {
    options.side = ParseHandSide(args.side);
    if (!options.side) ThrowUsage("--side " + args.side + ": use left or right");
  }
  if (!args.rig.empty()) {
    const RigFile rig = ReadRigYaml(args.rig);
    const RigCamera* camera = rig.rig.Find(args.camera);
    if (camera == nullptr) {
      ThrowBadInput("the rig has no camera '" + args.camera + "'", {args.rig},
                    "give --camera with one of the rig's camera names");
    }
    if (options.image_width == 0) options.image_width = camera->camera.width;
    if (options.image_height == 0) options.image_height = camera->camera.height;
  }
  const JsonDocuments documents = ReadJsonDocuments(args.input);
  KeypointImport result = ImportKeypoints(documents, format, options);
  bool has_time = result.has_time;
  long untimed = 0;
  if (!args.timestamps.empty()) {
    const FrameTimes times = ReadTimestampsCsv(args.timestamps, args.camera);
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
  } else if (args.fps > 0.0) {
    for (KeypointFrame& frame : result.frames) frame.t = frame.frame / args.fps;
    has_time = true;
  }
  if (untimed > 0) {
    ThrowBadInput(std::to_string(untimed) + " frames have no timestamp",
                  {args.timestamps},
                  "the timestamps file must list every frame of the keypoints");
  }
  for (const LineIssue& issue : result.skipped) {
    if (issue.line > 0) {
      spdlog::warn("{}:{}: skipped: {}", args.input, issue.line, issue.message);
    } else {
      spdlog::warn("skipped: {}", issue.message);
    }
  }
  WriteKeypointsJsonl(args.out, result.frames, has_time);
  if (args.json) {
    const nlohmann::json summary = {{"format", args.format},
                                    {"camera", args.camera},
                                    {"frames", result.frames.size()},
                                    {"hands", result.num_hands},
                                    {"skipped", result.skipped.size()},
                                    {"keypoints_outside_image", result.num_outside_image},
                                    {"has_time", has_time},
                                    {"out", args.out}};
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    std::printf("%zu frames, %d hands, %zu records skipped, %d keypoints outside the "
                "image kept as not detected -> %s%s\n",
                result.frames.size(), result.num_hands, result.skipped.size(),
                result.num_outside_image, args.out.c_str(),
                has_time ? "" : " (no times: give --timestamps or --fps)");
  }
  return 0;
}

}  // namespace

void AddHandsImport(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "import", "Convert MediaPipe, OpenPose or COCO-WholeBody/MMPose keypoints");
  auto args = std::make_shared<ImportArgs>();
  sub->add_option("--format", args->format, "mediapipe, openpose, coco-wholebody, mmpose")
      ->required();
  sub->add_option("--input", args->input, "A JSON / JSON-lines file or a folder of .json")
      ->required();
  sub->add_option("--camera", args->camera, "Camera name written into every frame")
      ->required();
  sub->add_option("--out", args->out, "Output keypoint JSON lines")->required();
  sub->add_option("--rig", args->rig, "Rig YAML: image size of the camera, and a check");
  sub->add_option("--width", args->width, "Image width, pixels (MediaPipe)");
  sub->add_option("--height", args->height, "Image height, pixels (MediaPipe)");
  sub->add_option("--timestamps", args->timestamps, "CSV frame,timestamp for \"t\"");
  sub->add_option("--fps", args->fps, "Frame rate for \"t\" = frame / fps");
  sub->add_flag("--swap-handedness", args->swap_handedness,
                "Swap left and right (MediaPipe labels assume a mirrored image)");
  sub->add_option("--side", args->side, "left or right: the hand of 21-keypoint MMPose");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Import(*args); }; });
}

}  // namespace hoikit::cli
