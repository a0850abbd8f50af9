// hoikit locate-points: camera poses from surveyed points and their annotated pixels
// (seed 003 B.1, pipeline/locate_points_stage.h); writes a rig YAML in the points'
// frame.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/locate_points_stage.h"
#include "hoikit/report/locate_points_report.h"

namespace hoikit::cli {

int RunLocatePoints(int argc, char** argv) {
  CLI::App app("Camera poses from surveyed 3D points and their annotated pixels (PnP per "
               "camera), written as a rig YAML in the points' frame",
               "hoikit locate-points");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  LocatePointsOptions options;
  std::string points, pixels, intrinsics, out;
  bool json = false;
  app.add_option("--points", points,
                 "Surveyed points CSV: id,x,y,z (metres, world frame)")
      ->required();
  app.add_option("--pixels", pixels,
                 "Folder of <camera>.csv: id,u,v (pixels) per camera")
      ->required();
  app.add_option("--intrinsics", intrinsics,
                 "Folder of <camera>.yaml intrinsics (as hoikit calibrate writes); one "
                 "camera per file")
      ->required();
  app.add_option("--out", out, "Rig YAML to write (frame \"world\")")->required();
  app.add_option("--threshold", options.pnp.inlier_threshold_px,
                 "Inlier reprojection error, pixels (default 5)")
      ->check(Above(0));
  app.add_option("--min-points", options.pnp.min_points,
                 "Fewest inlier points to locate a camera (default 6, at least 4)")
      ->check(AtLeast(4));
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.points = points;
    options.pixels = pixels;
    options.intrinsics = intrinsics;
    options.out = out;
    const LocatePointsSummary summary = LocateFromPoints(options);
    PrintLocatePointsReport(summary, json, stdout, stderr);
    return summary.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
