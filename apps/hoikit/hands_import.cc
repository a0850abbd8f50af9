// hoikit hands import: 2D hand keypoints from MediaPipe, OpenPose or COCO-WholeBody /
// MMPose into hoikit's keypoint JSON lines, one camera at a time
// (pipeline/hands_import_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_names.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/hands_import_stage.h"
#include "hoikit/report/hands_report.h"

namespace hoikit::cli {
namespace {

struct ImportArgs {
  std::string format, input, camera, out, rig, timestamps, side;
  int width = 0, height = 0;
  double fps = 0.0;
  bool swap_handedness = false, json = false;
};

int Import(const ImportArgs& args) {
  HandsImportOptions options;
  if (!ParseKeypointFormat(args.format, &options.format)) {
    ThrowUsage("--format " + args.format + " is unknown",
               "use mediapipe, openpose, coco-wholebody or mmpose");
  }
  options.format_name = args.format;
  options.import.camera = args.camera;
  options.import.image_width = args.width;
  options.import.image_height = args.height;
  options.import.swap_handedness = args.swap_handedness;
  if (!args.side.empty()) {
    options.import.side = ParseHandSide(args.side);
    if (!options.import.side) ThrowUsage("--side " + args.side + ": use left or right");
  }
  options.rig = args.rig;
  options.timestamps = args.timestamps;
  options.fps = args.fps;
  const HandsImportSummary summary = ImportHandKeypoints(
      args.input, args.out, options,
      [&](const LineIssue& issue) { LogSkippedImportRecord(issue, args.input); });
  // With the keypoints on stdout (--out -), the summary goes to stderr.
  FILE* where = args.out == "-" ? stderr : stdout;
  if (args.json) {
    std::fprintf(where, "%s\n", HandsImportJson(summary).dump(2).c_str());
  } else {
    PrintHandsImport(summary, where);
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
  sub->add_option("--out", args->out,
                  "Output keypoint JSON lines; '-' = stdout (the summary then goes to "
                  "stderr)")
      ->required();
  sub->add_option("--rig", args->rig, "Rig YAML: image size of the camera, and a check");
  SetsField(sub->add_option("--width", args->width, "Image width, pixels (MediaPipe)"),
            "HandsImportOptions::import.image_width");
  SetsField(sub->add_option("--height", args->height, "Image height, pixels (MediaPipe)"),
            "HandsImportOptions::import.image_height");
  sub->add_option("--timestamps", args->timestamps, "CSV frame,timestamp for \"t\"");
  sub->add_option("--fps", args->fps, "Frame rate for \"t\" = frame / fps");
  sub->add_flag("--swap-handedness", args->swap_handedness,
                "Swap left and right (MediaPipe labels assume a mirrored image)");
  sub->add_option("--side", args->side, "left or right: the hand of 21-keypoint MMPose");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] { *action = [args] { return Import(*args); }; });
}

}  // namespace hoikit::cli
