#include "hoikit/pipeline/simulate_handover_stage.h"

#include <chrono>
#include <cstdio>
#include <mutex>

#include "hoikit/core/parallel.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/handover/depth_png.h"
#include "hoikit/io/handover/detections_jsonl.h"
#include "hoikit/io/handover/handover_session.h"
#include "hoikit/io/handover/object_classes_csv.h"
#include "hoikit/io/handover/robot_jsonl.h"
#include "hoikit/io/handover/truth_jsonl.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

void HandoverSimSessionOptions::Check() const { world.Check(); }

namespace {

HandoverDetections ToDetections(const HandoverSimFrame& f) {
  HandoverDetections d;
  d.frame = f.frame;
  d.t = f.t;
  d.hands = f.detections.hands;
  for (std::size_t o = 0; o < f.detections.objects.size(); ++o) {
    ObjectDetection detection;
    detection.observation = f.detections.objects[o];
    detection.keypoints = f.detections.object_keypoints[o];
    d.objects.push_back(std::move(detection));
  }
  return d;
}

}  // namespace

HandoverTruth TruthOfSimFrame(const HandoverSimFrame& f) {
  HandoverTruth t;
  t.frame = f.frame;
  t.t = f.t;
  t.state = f.state;
  t.gate = f.gate;
  t.target = f.target;
  t.hand_visible = f.hand_visible;
  t.palm_in_cam = f.palm_in_cam;
  t.hand_object_distance_m = f.hand_object_distance_m;
  t.hand_object_gap_m = f.hand_object_gap_m;
  for (const HandoverSimObject& o : f.objects) {
    t.objects.push_back({o.id, o.class_name, o.box, o.visible, o.cam_from_object});
  }
  return t;
}

HandoverSimSessionSummary WriteHandoverSimSession(const std::filesystem::path& dir,
                                                  const HandoverSimSessionOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const HandoverWorldOptions& world = options.world;
  HandoverSessionFiles files;
  files.seed = world.seed;
  files.fps = world.fps;
  files.zone = HandoverSceneZone();
  files.sequences.resize(world.sequences);
  HandoverSimSessionSummary summary;
  summary.sequences.resize(world.sequences);
  summary.targets.resize(world.sequences);
  std::mutex mutex;
  ParallelFor(0, static_cast<std::size_t>(world.sequences), [&](std::size_t i) {
    std::vector<HandoverDetections> detections;
    std::vector<RobotSample> robot;
    std::vector<HandoverTruth> truth;
    int depth_frames = 0, dropped = 0;
    std::size_t bytes = 0;
    std::filesystem::path depth_dir;
    const HandoverSequenceInfo info = SimulateHandoverSequence(
        world, static_cast<int>(i), [&](HandoverSimFrame&& f) {
          if (depth_dir.empty()) {
            char name[16];
            std::snprintf(name, sizeof name, "seq%03zu", i);
            depth_dir = dir / "depth" / name;
          }
          if (f.depth) {
            bytes += WriteDepthPng(DepthFramePath(depth_dir, f.frame), *f.depth);
            ++depth_frames;
          } else {
            ++dropped;
          }
          detections.push_back(ToDetections(f));
          robot.push_back({f.frame, f.t, f.gripper_in_cam, f.contact});
          truth.push_back(TruthOfSimFrame(f));
        });
    const std::string& name = info.name;
    WriteDetectionsJsonl(dir / "detections" / (name + ".jsonl"), detections);
    WriteRobotJsonl(dir / "robot" / (name + ".jsonl"), robot);
    WriteTruthJsonl(dir / "ground_truth" / (name + ".jsonl"), truth);
    const std::lock_guard<std::mutex> lock(mutex);
    files.sequences[i] = {name,
                          info.frames,
                          "detections/" + name + ".jsonl",
                          "depth/" + name,
                          "robot/" + name + ".jsonl",
                          "ground_truth/" + name + ".jsonl"};
    summary.sequences[i] = name;
    summary.targets[i] = info.target_class;
    summary.frames += info.frames;
    summary.depth_frames += depth_frames;
    summary.dropped_depth += dropped;
    summary.depth_bytes += bytes;
  });
  WriteIntrinsicsYaml(dir / files.camera, HandoverCamera());
  WriteObjectClassesCsv(dir / files.objects, world.classes);
  WriteHandoverSession(dir, files);
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
