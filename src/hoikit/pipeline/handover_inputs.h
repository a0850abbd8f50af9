// Where the handover stage's frames come from. The stage (handover_stage.h) asks a
// HandoverFrameSource for each colour frame's detections, aligned depth and robot
// data, and, only for the object the proximity gate lets through, an
// ObjectKeypointSource for its 9 box keypoints: that is seed 002's saving (the keypoint
// network runs only when the hand holds an object). Today both read a handover
// session's files (SessionFrameSource); the detector and keypoint networks will
// implement the same two interfaces.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/interaction/depth_image.h"
#include "hoikit/interaction/observations.h"
#include "hoikit/io/handover/detections_jsonl.h"
#include "hoikit/io/handover/robot_jsonl.h"
#include "hoikit/object_pose/keypoint_pose.h"

namespace hoikit {

struct HandoverInput {
  std::int64_t frame = 0;
  double t = 0.0;  // seconds
  std::vector<HandObservation> hands;
  std::vector<ObjectObservation> objects;
  std::optional<DepthImage> depth;  // aligned to colour
  // "ok"; "none" (no depth for this sequence); "missing" (no depth frame);
  // "bad" (wrong size or type, unreadable), with the error in depth_message.
  std::string depth_status = "none";
  std::string depth_message;
  std::optional<RobotSample> robot;
  std::string source;  // "file:line", for messages
};

class HandoverFrameSource {
 public:
  virtual ~HandoverFrameSource() = default;
  // The next frame; nullopt at the end. A frame that cannot be read throws
  // hoikit::Error (kBadInput) naming it; the source has then consumed it, so the caller
  // may report it and call Next() again.
  virtual std::optional<HandoverInput> Next() = 0;
};

class ObjectKeypointSource {
 public:
  virtual ~ObjectKeypointSource() = default;
  // The 9 box keypoints of input.objects[object] (Objectron's order), or nullopt when
  // there are none for it.
  virtual std::optional<std::vector<ObjectKeypoint>> Keypoints(const HandoverInput& input,
                                                               int object) = 0;
};

// The depth frame `path` (io/handover/depth_png.h) for the colour frame `input`, checked
// against the colour image's width x height: depth_status "ok" with the depth, or
// "missing" (no such file) or "bad" (wrong size or type, unreadable) with the message
// naming the file; the frame goes on without depth either way.
void AttachDepthFrame(const std::filesystem::path& path, int width, int height,
                      HandoverInput* input);

// One sequence of a handover session on disk: its detections file line by line, the
// depth PNG of each frame from `depth_dir` (empty: no depth), the robot stream (empty
// path: none). The object keypoints are those the detections file carries.
class SessionFrameSource : public HandoverFrameSource, public ObjectKeypointSource {
 public:
  // Throws Error(kIo) when the detections or robot file cannot be read.
  SessionFrameSource(const std::filesystem::path& detections,
                     const std::filesystem::path& depth_dir,
                     const std::filesystem::path& robot, int width, int height);
  std::optional<HandoverInput> Next() override;
  std::optional<std::vector<ObjectKeypoint>> Keypoints(const HandoverInput& input,
                                                       int object) override;
  const std::vector<LineIssue>& robot_skipped() const { return robot_.skipped; }

 private:
  DetectionsReader reader_;
  std::filesystem::path depth_dir_;
  RobotStream robot_;
  int width_, height_;
  std::int64_t keypoints_frame_ = -1;
  std::vector<std::optional<std::vector<ObjectKeypoint>>> keypoints_;  // of the last frame
};

}  // namespace hoikit
