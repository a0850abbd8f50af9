// The subcommand table of the hoikit program. Each group lives in its own file and
// exposes Run<Group>(argc, argv): it parses its options with CLI11, calls one pipeline
// stage, prints through report/, and returns an exit code (0 ok, 2 usage, 3 bad input,
// 4 device/IO, 1 internal).
#pragma once

#include <functional>
#include <string_view>

namespace CLI {
class App;
}

namespace hoikit::cli {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string_view name;
  CommandFn run;
  std::string_view summary;
};

int RunVersion(int argc, char** argv);
int RunSimulate(int argc, char** argv);
int RunSync(int argc, char** argv);
int RunHands(int argc, char** argv);
int RunHandModel(int argc, char** argv);
int RunDemo(int argc, char** argv);
int RunRange(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunBoard(int argc, char** argv);
int RunRig(int argc, char** argv);
int RunLocate(int argc, char** argv);
int RunLocatePoints(int argc, char** argv);
int RunInteractionFields(int argc, char** argv);
int RunTrack(int argc, char** argv);
int RunCompare(int argc, char** argv);
int RunRun(int argc, char** argv);
int RunAcquire(int argc, char** argv);
int RunMass(int argc, char** argv);
int RunPhysics(int argc, char** argv);
int RunDataset(int argc, char** argv);
int RunDeviceSim(int argc, char** argv);
int RunHandover(int argc, char** argv);
int RunObject(int argc, char** argv);
int RunBatch(int argc, char** argv);
int RunReport(int argc, char** argv);

// A group with sub-subcommands (hoikit simulate box, hoikit simulate hands-mono): each
// lives in its own file and adds itself to the group's CLI::App, setting `action` to
// what runs when it is chosen. Options live in the closure (heap), not in globals.
using SubcommandAction = std::function<int()>;
using AddSubcommandFn = void (*)(CLI::App& group, SubcommandAction* action);

void AddSimulateBox(CLI::App& group, SubcommandAction* action);
void AddSimulateHandsMono(CLI::App& group, SubcommandAction* action);
void AddSimulateHandsMultiview(CLI::App& group, SubcommandAction* action);
void AddSimulateBoardRig(CLI::App& group, SubcommandAction* action);
void AddSimulateHandover(CLI::App& group, SubcommandAction* action);
void AddSimulateObjectMarkers(CLI::App& group, SubcommandAction* action);
inline constexpr AddSubcommandFn kSimulateWorlds[] = {
    AddSimulateBox, AddSimulateHandsMono, AddSimulateHandsMultiview, AddSimulateBoardRig,
    AddSimulateHandover, AddSimulateObjectMarkers};

// hoikit hands <step>: one file per step (hands_<step>.cc).
void AddHandsImport(CLI::App& group, SubcommandAction* action);
void AddHandsTriangulate(CLI::App& group, SubcommandAction* action);
void AddHandsDetect(CLI::App& group, SubcommandAction* action);
void AddHandsFit(CLI::App& group, SubcommandAction* action);
inline constexpr AddSubcommandFn kHandsCommands[] = {AddHandsDetect, AddHandsImport,
                                                     AddHandsTriangulate, AddHandsFit};

// hoikit eval <what>: one file per target (eval_<what>.cc).
void AddEvalHand(CLI::App& group, SubcommandAction* action);
void AddEvalObject(CLI::App& group, SubcommandAction* action);
void AddEvalFields(CLI::App& group, SubcommandAction* action);
void AddEvalActions(CLI::App& group, SubcommandAction* action);
void AddEvalMotion(CLI::App& group, SubcommandAction* action);
inline constexpr AddSubcommandFn kEvalTargets[] = {AddEvalHand, AddEvalObject,
                                                   AddEvalFields, AddEvalActions,
                                                   AddEvalMotion};

// hoikit range: streaming options on the group itself (range_stream.cc) and one file
// per subcommand (range_<step>.cc).
void AddRangeStream(CLI::App& group, SubcommandAction* action);
void AddRangeCalibrate(CLI::App& group, SubcommandAction* action);
void AddRangeEval(CLI::App& group, SubcommandAction* action);
// hoikit dataset <step>: one file per step (dataset_<step>.cc).
void AddDatasetExport(CLI::App& group, SubcommandAction* action);
void AddDatasetCheck(CLI::App& group, SubcommandAction* action);
inline constexpr AddSubcommandFn kDatasetCommands[] = {AddDatasetExport, AddDatasetCheck};

// hoikit object <step>: one file per step (object_<step>.cc).
void AddObjectRegister(CLI::App& group, SubcommandAction* action);
inline constexpr AddSubcommandFn kObjectCommands[] = {AddObjectRegister};

inline constexpr AddSubcommandFn kRangeCommands[] = {AddRangeCalibrate, AddRangeEval};

}  // namespace hoikit::cli
