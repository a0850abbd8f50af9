// hoikit rig convert: a rig between hoikit's YAML and other tools' formats.
//   hoikit rig convert IN OUT [--from FORMAT] [--to FORMAT]
#include <cstdio>

#include "commands.h"
#include "common.h"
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

}  // namespace

int RunRig(int argc, char** argv) {
  CLI::App app("Convert a rig between hoikit's rig YAML and other tools' formats",
               "hoikit rig");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  CLI::App* convert = app.add_subcommand(
      "convert", "Read a rig in one format and write it in another (docs/formats.md)");
  std::string in, out, from, to;
  convert->add_option("IN", in, "The rig to read (a file; colmap: its folder)")->required();
  convert->add_option("OUT", out, "The rig to write (colmap: a folder, created)")->required();
  convert->add_option("--from", from,
                      std::string("Format of IN when its name does not say: ") + kFormats);
  convert->add_option("--to", to,
                      std::string("Format of OUT when its name does not say: ") + kFormats);
  AddCommonFlags(*convert, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    RigConvertOptions options;
    options.from = FormatOption(from, "--from");
    options.to = FormatOption(to, "--to");
    PrintRigConversion(ConvertRig(in, out, options), stdout);
    return 0;
  });
}

}  // namespace hoikit::cli
