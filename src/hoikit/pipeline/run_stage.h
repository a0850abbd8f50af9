// `hoikit run SESSION`: every stage of a session in order: calibrate, locate, then
// track (when locate wrote a rig). A camera that fails calibrate or locate, or a step
// at which the track stage finds no object pose, is reported in its stage's summary
// and the stages go on with the rest; NumFailed() counts them. A stage that cannot
// run at all (a missing or malformed session file) throws, as it does alone.
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/pipeline/locate_stage.h"
#include "hoikit/pipeline/track_stage.h"

namespace hoikit {

struct RunOptions {
  CalibrateOptions calibrate;
  LocateOptions locate;
  TrackStageOptions track;

  void Check() const;
};

struct RunSummary {
  CalibrateSummary calibrate;
  LocateSummary locate;
  TrackStageSummary track;  // steps_total 0 when the track did not run
  double seconds = 0.0;     // wall time of the three stages

  // The track ran (locate wrote results/rig.yaml).
  bool Tracked() const { return track.steps_total > 0; }
  // Cameras that failed calibrate or locate, plus the steps where the track found no
  // object pose (0: every stage did all of its work).
  int NumFailed() const;
  // One paragraph: each stage's brief report, then the total time.
  std::string BriefReport() const;
};

RunSummary RunSession(const std::filesystem::path& session, const RunOptions& options);

}  // namespace hoikit
