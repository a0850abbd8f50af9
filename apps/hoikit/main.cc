// hoikit: measuring hands and objects with cameras. `hoikit <command> --help` for each.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "command.h"
#include "hoikit/geometry/ceres_logging.h"

namespace hoikit::cli {

// Each group's entry point, defined in the group's own file (<group>.cc). Declared
// here, where the table is the only caller, so adding a command recompiles this file
// and the new one, not every command.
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
int RunTouch(int argc, char** argv);

namespace {

// One row per subcommand group, in pipeline order (DESIGN.md).
constexpr Command kCommands[] = {
    {"acquire", RunAcquire,
     "Drive the acquisition box over its serial port; capture sessions"},
    {"simulate", RunSimulate, "Write a synthetic capture session with ground truth"},
    {"sync", RunSync, "Match the cameras' frames by timestamps; clock offsets"},
    {"hands", RunHands, "Hand keypoints: import from other tools, triangulate in 3D"},
    {"hand-model", RunHandModel, "Hand mesh models: import MANO, make the stand-in"},
    {"range", RunRange, "Monocular hand distance and floating touch"},
    {"touch", RunTouch, "Floating touch live: detector, distance, events, latency"},
    {"handover", RunHandover, "Handover perception: gate, object pose, state"},
    {"calibrate", RunCalibrate,
     "Camera intrinsics from chessboard, ChArUco or AprilGrid views"},
    {"board", RunBoard, "A printable calibration board (SVG or PNG) at true size"},
    {"rig", RunRig,
     "Convert a rig to and from Kalibr, aniposelib, MC-Calib, COLMAP, OpenCV"},
    {"locate", RunLocate, "Camera poses in the box frame from its markers"},
    {"locate-points", RunLocatePoints,
     "Camera poses from surveyed points and their pixels"},
    {"object", RunObject, "Object mesh poses from the markers on its surface"},
    {"track", RunTrack, "Object and fingertip poses per step from their markers"},
    {"mass", RunMass,
     "Mass, centre of mass and inertia of the object from its configuration"},
    {"physics", RunPhysics,
     "Forces vs poses per step; mass and centre of mass from the forces"},
    {"dataset", RunDataset, "Export sessions as a learning dataset with inertial labels"},
    {"run", RunRun, "Run every stage on a session (calibrate, locate, track)"},
    {"report", RunReport, "One self-contained HTML page of a session, with a 3D scene"},
    {"batch", RunBatch, "Run session stages over many sessions, locally or on Slurm"},
    {"compare", RunCompare,
     "Compare a synthetic session's results with its ground truth"},
    {"interaction-fields", RunInteractionFields,
     "True interaction fields of meshes per frame"},
    {"eval", RunEval,
     "Benchmark metrics: FreiHAND/HO-3D/DexYCB hands, BOP/YCB-V objects"},
    {"demo", RunDemo, "Simulate the default session and show what hoikit makes of it"},
    {"device-sim", RunDeviceSim, "Simulate the acquisition box's device on a terminal"},
    {"version", RunVersion, "Print the version"},
};

void PrintUsage(FILE* out) {
  std::fprintf(out,
               "hoikit - measure hands and objects with cameras\n\n"
               "Usage: hoikit <command> [options]   (hoikit <command> --help)\n\n"
               "Commands:\n");
  int width = 0;  // the longest name's, so the summaries line up
  for (const Command& c : kCommands)
    width = std::max(width, static_cast<int>(c.name.size()));
  for (const Command& c : kCommands) {
    std::fprintf(out, "  %-*.*s  %.*s\n", width, static_cast<int>(c.name.size()),
                 c.name.data(), static_cast<int>(c.summary.size()), c.summary.data());
  }
  std::fprintf(out,
               "\nExit codes: 0 ok, 1 internal error, 2 usage, 3 bad input, "
               "4 device or I/O error.\n");
}

}  // namespace
}  // namespace hoikit::cli

int main(int argc, char** argv) {
  using namespace hoikit::cli;
  hoikit::RouteCeresLogging(argv[0]);  // Ceres' glog lines into hoikit's logger
  if (argc < 2) {
    PrintUsage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(stdout);
    return 0;
  }
  if (name == "--version") return RunVersion(argc - 1, argv + 1);
  for (const Command& c : kCommands) {
    if (c.name == name) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "hoikit: unknown command '%s'\n\n", argv[1]);
  PrintUsage(stderr);
  return 2;
}
