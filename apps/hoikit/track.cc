// hoikit track SESSION: object and fingertip poses per step from the capture images
// (seed 004 §5.2.2-5.2.3); writes results/object_poses.yaml,
// fingertip_poses.yaml, contacts.csv, meshes/, scene.mlp and track_summary.json.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/track_stage.h"
#include "hoikit/report/track_report.h"

namespace hoikit::cli {

int RunTrack(int argc, char** argv) {
  CLI::App app("Track the object and the fingertips in every capture step",
               "hoikit track");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, rig;
  bool json = false;
  TrackStageOptions options;
  app.add_option("session", session, "Session folder (after hoikit locate)")->required();
  app.add_option("--rig", rig,
                 "Rig file to track with instead of SESSION/results/rig.yaml (e.g. "
                 "SESSION/ground_truth/rig.yaml)");
  app.add_flag("--rigid-grasp", options.rigid_grasp_poses,
               "Write one object_from_finger for all steps for the rigid fingers (all "
               "but the spring thumb), solved jointly over the steps");
  app.add_option("--pad", options.contact.pad_m,
                 "Silicone pad thickness over each fingertip sensor, metres")
      ->capture_default_str();
  bool whole_image_search = false;
  app.add_flag("--whole-image-search", whole_image_search,
               "Search every capture image whole for markers (default: after each "
               "camera's first step, only around where the object's and the fingertips' "
               "markers were at its previous step, the whole image when that may miss "
               "one; the same poses, about half the detection time)");
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    options.rig = rig;
    options.region_search.enabled = !whole_image_search;
    const TrackStageSummary summary = TrackSession(session, options);
    PrintTrackReport(summary, json, stdout, stderr);
    // Steps without an object pose are reported, not an error (`hoikit run` counts
    // them as failures of the stage).
    return 0;
  });
}

}  // namespace hoikit::cli
