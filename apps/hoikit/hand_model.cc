// hoikit hand-model <step>: hoikit's hand mesh model files (.hkm): import a user's MANO
// pickle, make the licence-free stand-in, describe a file (pipeline/hand_model_stage.h).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "command_group.h"
#include "hoikit/core/error.h"
#include "hoikit/core/subprocess.h"
#include "hoikit/pipeline/hand_model_stage.h"
#include "hoikit/report/hand_model_report.h"

namespace hoikit::cli {
namespace {

HandSide ParseSideOption(const std::string& side) {
  const std::optional<HandSide> parsed = ParseHandSide(side);
  if (!parsed) ThrowUsage("--side " + side + ": use right or left");
  return *parsed;
}

struct ModelImportArgs {
  std::string pickle, out, side, python = "/usr/bin/python3", tools, tips = "smplx",
                                 right_model, posedirs = "auto";
  bool keep_left_shapedirs = false, json = false;
};

void AddImport(CLI::App& group, SubcommandAction* action, const std::string& exe_dir) {
  CLI::App* sub = group.add_subcommand(
      "import", "Convert a MANO model pickle (MANO_RIGHT.pkl / MANO_LEFT.pkl) to .hkm");
  auto args = std::make_shared<ModelImportArgs>();
  sub->add_option("pickle", args->pickle, "MANO_RIGHT.pkl or MANO_LEFT.pkl (MANO v1.2)")
      ->required();
  sub->add_option("--out", args->out, "The .hkm file to write")->required();
  sub->add_option("--side", args->side,
                  "right or left (default: from the file name, RIGHT / LEFT)");
  sub->add_flag("--keep-left-shapedirs", args->keep_left_shapedirs,
                "Keep MANO_LEFT's shapedirs as released (default: negate their x "
                "components, the vchoutas/smplx#48 fix)");
  sub->add_option(
      "--right-model", args->right_model,
      "A left import: MANO_RIGHT.pkl of the same release; shapedirs are fixed "
      "only if their x components equal its (default: the RIGHT file beside "
      "the LEFT one, if any)");
  sub->add_option("--tips", args->tips,
                  "Fingertip vertices: smplx (744,320,443,554,671; HaMeR), manotorch, "
                  "or five comma-separated ids")
      ->capture_default_str();
  sub->add_option("--posedirs", args->posedirs,
                  "Pose blend shapes' precision: half (11 bits with a power-of-two scale "
                  "per 16 vertices and feature: the fast forward pass; the summary bounds "
                  "how far it moves a vertex), float32, or auto (half when that bound is "
                  "at most 10 um, else float32)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "half", "float32"}));
  sub->add_option("--python", args->python, "Python 3 with numpy that runs the converter")
      ->capture_default_str();
  sub->add_option("--tools", args->tools,
                  "Folder of import_mano.py (default: $HOIKIT_TOOLS_DIR/mano, the "
                  "install's share/hoikit/tools/mano, the source tree's tools/mano)");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args, exe_dir] {
    *action = [args, exe_dir] {
      HandModelImportOptions options;
      options.python = args->python;
      options.tools_dir = args->tools;
      options.executable_dir = exe_dir;
      if (!args->side.empty()) options.side = ParseSideOption(args->side);
      options.keep_left_shapedirs = args->keep_left_shapedirs;
      options.right_model = args->right_model;
      options.tips = args->tips;
      options.posedirs = args->posedirs;
      const HandModelImportSummary summary =
          ImportManoModel(args->pickle, args->out, options);
      if (args->json) {
        std::printf("%s\n", HandModelImportJson(summary).dump().c_str());
      } else {
        PrintHandModelImport(summary, stdout);
      }
      return 0;
    };
  });
}

struct StandInArgs {
  std::string out, side = "right";
  bool json = false;
};

void AddMakeStandIn(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "make-standin", "Write hoikit's licence-free stand-in hand model (not MANO)");
  auto args = std::make_shared<StandInArgs>();
  sub->add_option("--out", args->out, "The .hkm file to write")->required();
  sub->add_option("--side", args->side, "right or left")->capture_default_str();
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] {
    *action = [args] {
      const HandModelInfo info = MakeStandInModel(ParseSideOption(args->side), args->out);
      if (args->json) {
        std::printf("%s\n", HandModelInfoJson(info).dump().c_str());
      } else {
        PrintHandModelInfo(info, stdout);
      }
      return 0;
    };
  });
}

struct InfoArgs {
  std::string file;
  bool json = false;
};

void AddInfo(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand("info", "Describe a hand mesh model file (.hkm)");
  auto args = std::make_shared<InfoArgs>();
  sub->add_option("file", args->file, "The .hkm file")->required();
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([action, args] {
    *action = [args] {
      const HandModelInfo info = HandModelInfoOfFile(args->file);
      if (args->json) {
        std::printf("%s\n", HandModelInfoJson(info).dump().c_str());
      } else {
        PrintHandModelInfo(info, stdout);
      }
      return 0;
    };
  });
}

}  // namespace

int RunHandModel(int argc, char** argv) {
  CLI::App app("Hand mesh models (.hkm): import MANO, make the stand-in, describe",
               "hoikit hand-model");
  app.require_subcommand(1);
  SubcommandAction action;
  AddImport(app, &action, CurrentExecutable(argv[0]).parent_path().string());
  AddMakeStandIn(app, &action);
  AddInfo(app, &action);
  return RunCommandGroup(app, argc, argv, action);
}

}  // namespace hoikit::cli
