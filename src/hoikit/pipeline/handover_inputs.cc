#include "hoikit/pipeline/handover_inputs.h"

#include "hoikit/core/error.h"
#include "hoikit/io/handover/depth_png.h"

namespace hoikit {

void AttachDepthFrame(const std::filesystem::path& path, int width, int height,
                      HandoverInput* input) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    input->depth_status = "missing";
    input->depth_message = path.string() + ": no depth frame";
    return;
  }
  try {
    input->depth = ReadDepthPng(path, width, height);
    input->depth_status = "ok";
  } catch (const Error& e) {
    input->depth.reset();
    input->depth_status = "bad";
    input->depth_message = FormatError(e);
  }
}

SessionFrameSource::SessionFrameSource(const std::filesystem::path& detections,
                                       const std::filesystem::path& depth_dir,
                                       const std::filesystem::path& robot, int width,
                                       int height)
    : reader_(detections.string()), depth_dir_(depth_dir), width_(width), height_(height) {
  if (!robot.empty()) robot_ = ReadRobotJsonl(robot);
}

std::optional<HandoverInput> SessionFrameSource::Next() {
  std::optional<HandoverDetections> d = reader_.Next();
  if (!d) return std::nullopt;
  HandoverInput input;
  input.frame = d->frame;
  input.t = d->t;
  input.hands = std::move(d->hands);
  keypoints_frame_ = d->frame;
  keypoints_.clear();
  for (ObjectDetection& o : d->objects) {
    input.objects.push_back(std::move(o.observation));
    keypoints_.push_back(std::move(o.keypoints));
  }
  if (!depth_dir_.empty()) {
    AttachDepthFrame(DepthFramePath(depth_dir_, d->frame), width_, height_, &input);
  }
  const auto robot = robot_.by_frame.find(d->frame);
  if (robot != robot_.by_frame.end()) input.robot = robot->second;
  return input;
}

std::optional<std::vector<ObjectKeypoint>> SessionFrameSource::Keypoints(
    const HandoverInput& input, int object) {
  if (input.frame != keypoints_frame_ || object < 0 ||
      object >= static_cast<int>(keypoints_.size())) {
    return std::nullopt;
  }
  return keypoints_[object];
}

}  // namespace hoikit
