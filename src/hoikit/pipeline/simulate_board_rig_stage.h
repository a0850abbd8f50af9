// hoikit simulate board-rig as a stage: builds the shared-board rig world
// (sim/board_rig_world.h) and writes it as plain image folders, the way a user's
// synchronised rig records a board sequence, with its ground truth. The folder's
// layout and every file are those of io/session/board_rig_folder.h (board_rig.yaml,
// images/<camera>/NNN.png, ground_truth/: rig, intrinsics, board poses, the true
// corners of every image, visibility.csv), each written through io/.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "hoikit/sim/board_rig_world.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"

namespace hoikit {

struct BoardRigSessionOptions {
  BoardRigWorldOptions world;
  RenderOptions render;
  LightFalloffOptions light;
  std::string source;       // recorded in board_rig.yaml, e.g. the command line
  int png_compression = 1;  // zlib level 0-9 (Huffman-only strategy)
  // Called once per image written, possibly from several threads; may be empty.
  std::function<void()> on_image;

  void Check() const;
};

struct BoardRigSessionSummary {
  int cameras = 0;
  int moments = 0;
  int images = 0;
  int shared_moments = 0;         // placed in the working volume for all cameras
  int moments_seen_by_all = 0;    // the board whole in every camera
  std::vector<int> full_views;    // per camera: moments with the whole board in view
  std::size_t board_corners = 0;  // visible corners over all images
  int partial_views = 0;  // images showing some of the board's corners, not all
  std::size_t bytes_written = 0;
  double seconds_world = 0.0;
  double seconds_render = 0.0;
  double seconds_total = 0.0;
};

// Writes the world under `root` (created if missing). Throws Error(kIo) naming the
// path when it cannot be written.
BoardRigSessionSummary WriteBoardRigSession(const std::filesystem::path& root,
                                            const BoardRigSessionOptions& options);

// The image of `camera` at `moment`: root/images/<camera>/NNN.png.
std::filesystem::path BoardRigImage(const std::filesystem::path& root,
                                    const std::string& camera, int moment);

}  // namespace hoikit
