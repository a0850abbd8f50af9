// hoikit hands <step>: 2D hand keypoints in, 3D hand keypoints out. Each step adds
// itself from its own file (hands_<step>.cc) through kHandsCommands.
#include "command_group.h"

namespace hoikit::cli {

int RunHands(int argc, char** argv) {
  CLI::App app("Hand keypoints: detect, import, triangulate", "hoikit hands");
  return RunCommandGroup(app, kHandsCommands, argc, argv);
}

}  // namespace hoikit::cli
