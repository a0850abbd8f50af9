// hoikit range: monocular hand ranging and floating touch (seed 000).
//   hoikit range --camera CAM.yaml --keypoints FILE.jsonl   stream (range_stream.cc)
//   hoikit range calibrate ...                              subject (range_calibrate.cc)
//   hoikit range eval DIR                                   benchmark (range_eval.cc)
#include "command_group.h"

namespace hoikit::cli {

// The streaming options and the subcommands, each defined in its own file.
void AddRangeStream(CLI::App& group, SubcommandAction* action);
void AddRangeCalibrate(CLI::App& group, SubcommandAction* action);
void AddRangeEval(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kRangeCommands[] = {AddRangeCalibrate, AddRangeEval};

int RunRange(int argc, char** argv) {
  CLI::App app(
      "Monocular hand ranging and floating touch (the models of \"A Monocular "
      "Ranging Method in Floating Touch System\" and hoikit's own). Without a "
      "subcommand: stream keypoints to distances and touch events.",
      "hoikit range");
  app.require_subcommand(0, 1);
  SubcommandAction stream, action;
  AddRangeStream(app, &stream);
  for (const AddSubcommandFn add : kRangeCommands) add(app, &action);
  return RunCommandGroup(app, argc, argv, action, stream);
}

}  // namespace hoikit::cli
