#include "hoikit/report/simulate_report.h"

namespace hoikit {

void PrintBoxSimulation(const std::filesystem::path& out,
                        const BoxSessionOptions& options, const BoxSessionSummary& s,
                        FILE* file) {
  const int width = options.world.lens.width;
  const int height = options.world.lens.height;
  const double pixels = static_cast<double>(s.images) * width * height;
  std::fprintf(file, "wrote %s\n", out.string().c_str());
  std::fprintf(file, "  cameras       %d (left, right, top, front), %dx%d, wide-angle lens\n",
               s.cameras, width, height);
  std::fprintf(file,
               "  calibration   %d images (%d chessboard views per camera, board %s), "
               "%zu board corners\n",
               s.cameras * s.calib_views, s.calib_views,
               options.calib.board.ToString().c_str(), s.board_corners);
  std::fprintf(file,
               "  capture       %d images (%d steps x %.1f deg), %zu visible marker "
               "corners\n",
               s.cameras * s.steps, s.steps, 360.0 / s.steps, s.marker_corners);
  std::fprintf(file,
               "  forces        capture/forces.csv (4 fingertips x %d steps; smallest "
               "true force %.2f N)\n",
               s.steps, s.min_normal_force_n);
  std::fprintf(file,
               "  ground truth  ground_truth/ (intrinsics, rig, object and fingertip "
               "poses, mass properties, contact forces, corners of every image)\n");
  std::fprintf(file, "  images        %d PNG, %.1f MB, %.1f %% of pixels supersampled\n",
               s.images, s.bytes_written / 1e6, 100.0 * s.pixels_supersampled / pixels);
  std::fprintf(file,
               "timing (wall s): world %.2f, camera rays %.2f, calibration %.2f, "
               "capture %.2f, total %.2f\n",
               s.seconds_world, s.seconds_rays, s.seconds_calib, s.seconds_capture,
               s.seconds_total);
}

void PrintBoardRigSimulation(const std::filesystem::path& out,
                             const BoardRigSessionOptions& options,
                             const BoardRigSessionSummary& s, FILE* file) {
  const std::string root = out.string();
  const std::string board = options.world.Target().ToString();
  std::fprintf(file, "wrote %s\n", root.c_str());
  std::fprintf(file, "  cameras       %d (cam0 = reference), %dx%d, mixed lenses on an arc\n",
               s.cameras, options.world.lens.width, options.world.lens.height);
  std::fprintf(file,
               "  moments       %d (%d in the shared volume, %d pushed to one camera's "
               "image edges); board %s\n",
               s.moments, s.shared_moments, s.moments - s.shared_moments, board.c_str());
  std::fprintf(file, "  whole board   in every camera at %d moments; per camera:",
               s.moments_seen_by_all);
  for (int c = 0; c < s.cameras; ++c) std::fprintf(file, " cam%d %d", c, s.full_views[c]);
  std::fprintf(file, "\n");
  std::fprintf(file,
               "  images        %d PNG under images/<camera>/, %.1f MB, %zu visible "
               "corners, %d images with part of the board\n",
               s.images, s.bytes_written / 1e6, s.board_corners, s.partial_views);
  std::fprintf(file,
               "  ground truth  ground_truth/ (rig.yaml with cam_from_ref, intrinsics, "
               "board poses, corners of every image, visibility.csv)\n");
  std::fprintf(file, "  calibrate     hoikit calibrate");
  for (int c = 0; c < s.cameras; ++c) {
    std::fprintf(file, " --images cam%d=%s/images/cam%d", c, root.c_str(), c);
  }
  std::fprintf(file, " --board %s --out %s/results/rig.yaml\n", board.c_str(),
               root.c_str());
  std::fprintf(file,
               "  compare       hoikit compare --rig %s/results/rig.yaml --truth "
               "%s/ground_truth/rig.yaml\n",
               root.c_str(), root.c_str());
  std::fprintf(file, "timing (wall s): world %.2f, render %.2f, total %.2f\n",
               s.seconds_world, s.seconds_render, s.seconds_total);
}

}  // namespace hoikit
