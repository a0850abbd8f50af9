#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

#include <string>

#include "hoikit/core/atomic_file.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/sync_files.h"

namespace hoikit {

namespace fs = std::filesystem;

void HandsMultiviewSessionOptions::Check() const { world.Check(); }

MultiviewTruth ToMultiviewTruth(const HandsMultiviewWorld& world) {
  MultiviewTruth truth;
  truth.true_time = world.true_time;
  truth.points = world.truth;
  for (std::size_t c = 0; c < world.cameras.size(); ++c) {
    const CameraCapture& capture = world.cameras[c];
    const std::string& name = world.rig.cameras[c].name;
    CameraTruth camera;
    camera.offset_s = capture.offset_s;
    camera.first_true_frame = capture.first_true_frame;
    for (std::size_t i = 0; i < capture.labels.size(); ++i) {
      camera.labels[capture.times.frames[i]] = capture.labels[i];
    }
    truth.camera_names.push_back(name);
    truth.cameras[name] = std::move(camera);
  }
  return truth;
}

void WriteHandsMultiviewWorld(const fs::path& dir, const HandsMultiviewWorld& world) {
  for (const char* sub : {"timestamps", "sync", "keypoints", "ground_truth/labels"}) {
    CreateOutputFolder(dir / sub);
  }
  RigFile rig;
  rig.rig = world.rig;
  rig.frame = "table";
  WriteRigYaml(dir / "rig.yaml", rig);
  WriteEventsCsv(dir / "sync" / "events.csv", world.event_times);
  for (std::size_t c = 0; c < world.cameras.size(); ++c) {
    const CameraCapture& capture = world.cameras[c];
    const std::string& name = world.rig.cameras[c].name;
    WriteTimestampsCsv(dir / "timestamps" / (name + ".csv"), capture.times);
    WriteKeypointsJsonl(dir / "keypoints" / (name + ".jsonl"), capture.keypoints);
  }
  WriteMultiviewTruth(dir, ToMultiviewTruth(world));
}

HandsMultiviewSessionSummary WriteHandsMultiviewSession(
    const fs::path& dir, const HandsMultiviewSessionOptions& options) {
  options.Check();
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(options.world);
  WriteHandsMultiviewWorld(dir, world);
  HandsMultiviewSessionSummary summary;
  summary.cameras = static_cast<int>(world.rig.cameras.size());
  summary.frames = static_cast<int>(world.truth.size());
  for (const CameraCapture& capture : world.cameras) {
    for (std::size_t i = 0; i < capture.keypoints.size(); ++i) {
      for (const HandDetection& hand : capture.keypoints[i].hands) {
        ++summary.hand_views;
        const std::string& labels =
            capture.labels[i][hand.side == HandSide::kLeft ? 0 : 1];
        summary.gross_error_views += labels.find_first_of("dfh") != std::string::npos;
      }
    }
  }
  return summary;
}

}  // namespace hoikit
