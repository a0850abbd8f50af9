#include "hoikit/pipeline/simulate_hands_multiview_stage.h"

#include <string>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/benchmarks/mesh_poses_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/hands/hand_mesh_file.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/hands/mesh_truth_jsonl.h"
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
  if (!world.mesh_truth.empty()) {
    MeshTruthFrames frames(world.mesh_truth.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      for (int s = 0; s < 2; ++s) {
        const HandMeshModel& model = *world.hand_models[s];
        MeshHandTruth truth;
        truth.model = model.arrays().description;
        truth.parameters = world.mesh_truth[k][s];
        truth.vertices = PoseHandMesh(model, HandPoseSpace{}, truth.parameters).vertices;
        frames[k][s] = std::move(truth);
      }
    }
    WriteMeshTruthJsonl(dir, world.true_time, frames);
  }
  if (world.held_object) {
    CreateOutputFolder(dir / "object");
    const HeldObject& object = *world.held_object;
    PlyMesh ply;
    for (Eigen::Index v = 0; v < object.mesh.vertices.cols(); ++v)
      ply.vertices.push_back(object.mesh.vertices.col(v));
    for (Eigen::Index f = 0; f < object.mesh.faces.cols(); ++f)
      ply.faces.push_back({object.mesh.faces(0, f), object.mesh.faces(1, f),
                           object.mesh.faces(2, f)});
    ply.comment = "hoikit simulate hands-multiview: the held object";
    WritePlyAscii(dir / "object" / "object.ply", ply);
    // In the first camera's frame numbers (frame f is true frame f + first_true_frame).
    const int first = world.cameras.at(0).first_true_frame;
    MeshPoses poses;
    for (std::size_t k = first; k < object.rig_from_object.size(); ++k) {
      poses[static_cast<int>(k) - first]['o'] = object.rig_from_object[k];
    }
    WriteMeshPosesCsv(dir / "object" / "poses.csv", poses);
  }
}

HandsMultiviewSessionSummary WriteHandsMultiviewSession(
    const fs::path& dir, const HandsMultiviewSessionOptions& options) {
  options.Check();
  HandsMultiviewOptions world_options = options.world;
  if (world_options.mesh_hands) {
    const fs::path* files[2] = {&options.left_model, &options.right_model};
    for (int s = 0; s < 2; ++s) {
      if (world_options.hand_models[s] || files[s]->empty()) continue;
      HandMeshArrays arrays = ReadHandMeshFile(*files[s]);
      const HandSide side = s == 0 ? HandSide::kLeft : HandSide::kRight;
      if (arrays.side != side) {
        ThrowBadInput(std::string("a ") + (s == 0 ? "right" : "left") +
                          "-hand model given for the " + (s == 0 ? "left" : "right") +
                          " hand",
                      {files[s]->string()});
      }
      world_options.hand_models[s] = std::make_shared<const HandMeshModel>(std::move(arrays));
    }
  }
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(world_options);
  WriteHandsMultiviewWorld(dir, world);
  HandsMultiviewSessionSummary summary;
  summary.cameras = static_cast<int>(world.rig.cameras.size());
  summary.frames = static_cast<int>(world.truth.size());
  summary.mesh_hands = !world.mesh_truth.empty();
  for (int s = 0; s < 2 && summary.mesh_hands; ++s) {
    summary.hand_models[s] = world.hand_models[s]->arrays().description;
  }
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
