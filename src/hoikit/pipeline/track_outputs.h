// The files of the track stage (track_stage.h): poses, contacts, meshes, the MeshLab
// scene and the JSON summary, all under SESSION/results/.
#pragma once

#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/track_stage.h"

namespace hoikit {

// The object_from_finger written for finger `f` at `step`: the per-step estimate, or
// with `rigid_grasp_poses` the joint one of a rigid finger (when the object has a pose
// at that step); nullptr when there is none.
const Rigid3d* FingerPoseToWrite(const TrackResult& result, const StepTrack& step,
                                 std::size_t f, bool rigid_grasp_poses);

// Writes every output but the JSON summary and appends the paths (the summary's
// included) to summary->outputs.
void WriteTrackOutputs(const SessionLayout& layout, const TrackInput& input,
                       bool rigid_grasp_poses, TrackStageSummary* summary);

// results/track_summary.json (io/tracking/track_summary_json.h), which the stage
// writes last so that it holds the timing.
std::filesystem::path TrackSummaryPath(const SessionLayout& layout);

}  // namespace hoikit
