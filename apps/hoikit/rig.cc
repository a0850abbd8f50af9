// hoikit rig convert: a rig between hoikit's YAML and other tools' formats.
//   hoikit rig convert IN OUT [--from FORMAT] [--to FORMAT]
#include <cstdio>

#include <memory>

#include "command_group.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/rig_convert_stage.h"
#include "hoikit/report/rig_report.h"

namespace hoikit::cli {
namespace {

constexpr const char* kFormats =
    "hoikit (rig YAML), opencv (stereo YAML: M1 D1 M2 D2 R T), kalibr (camchain.yaml, "
    "T_cn_cnm1), anipose (aniposelib calibration.toml), mccalib "
    "(calibrated_cameras_data.yml), colmap (a folder with cameras.txt and images.txt)";

std::optional<RigFormat> FormatOption(const std::string& text, const std::string& flag) {
  if (text.empty()) return std::nullopt;
  RigFormat format;
  if (!ParseRigFormat(text, &format)) {
    ThrowUsage(flag + " " + text + ": unknown format", std::string("use one of ") + kFormats);
  }
  return format;
}

void AddRigConvert(CLI::App& group, SubcommandAction* action) {
  CLI::App* convert = group.add_subcommand(
      "convert", "Read a rig in one format and write it in another (docs/formats.md)");
  struct Args {
    std::string in, out, from, to;
  };
  auto args = std::make_shared<Args>();
  convert->add_option("IN", args->in, "The rig to read (a file; colmap: its folder)")
      ->required();
  convert->add_option("OUT", args->out, "The rig to write (colmap: a folder, created)")
      ->required();
  convert->add_option("--from", args->from,
                      std::string("Format of IN when its name does not say: ") + kFormats);
  convert->add_option("--to", args->to,
                      std::string("Format of OUT when its name does not say: ") + kFormats);
  convert->callback([action, args] {
    *action = [args] {
      RigConvertOptions options;
      options.from = FormatOption(args->from, "--from");
      options.to = FormatOption(args->to, "--to");
      PrintRigConversion(ConvertRig(args->in, args->out, options), stdout);
      return 0;
    };
  });
}

constexpr AddSubcommandFn kRigCommands[] = {AddRigConvert};

}  // namespace

int RunRig(int argc, char** argv) {
  CLI::App app("Convert a rig between hoikit's rig YAML and other tools' formats",
               "hoikit rig");
  return RunCommandGroup(app, kRigCommands, argc, argv);
}

}  // namespace hoikit::cli
