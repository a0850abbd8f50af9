// The handover stage's frames from the networks instead of a session's files
// (handover_inputs.h): each frame of a video, camera or image folder
// (acquire/frame_stream.h) through MediaPipe's hand detector (detect/hand_tracker.h,
// tracked from frame to frame) and Objectron's object detector (detect/object_detector.h,
// every frame: the gate needs every object's box); the 9 box keypoints come from the
// category's 3D box model (detect/box_keypoint_model.h) only when the proximity gate
// asks for them (seed 002's saving).
//
// Detector classes become the class table's names: Coffee cup → cup, Mug → mug,
// Bottle → bottle, Box → box, Book → book, Camera → camera, Footwear, Boot and High
// heels → shoe. Boxes of other classes (Person, Table, Car, ...) and of classes the
// table lacks are not handover objects and are dropped. Box models exist for cup and mug
// (Objectron's cup), camera and shoe (sneakers); other classes are gated but get no
// keypoints. A keypoint's confidence is the crop's presence (the model has no
// per-keypoint one). No depth, no robot stream.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "hoikit/acquire/frame_stream.h"
#include "hoikit/detect/box_keypoint_model.h"
#include "hoikit/detect/hand_tracker.h"
#include "hoikit/detect/object_detector.h"
#include "hoikit/object_pose/object_classes.h"
#include "hoikit/pipeline/handover_inputs.h"

namespace hoikit {

struct HandoverNetworkOptions {
  HandTrackerOptions hands;         // models_dir is also the object models' folder
  ObjectDetectorOptions objects;    // score, NMS, boxes per frame
  double min_box_presence = 0.1;    // box model presence below which: no keypoints

  void Check() const;
};

// The table name of detector class `class_id`, or empty when it is not one.
std::string HandoverClassName(int class_id);

class NetworkFrameSource : public HandoverFrameSource, public ObjectKeypointSource {
 public:
  // Loads the hand and object detectors (Error(kBadInput) naming a missing model).
  NetworkFrameSource(std::unique_ptr<FrameStream> frames, const ObjectClasses& classes,
                     const HandoverNetworkOptions& options);
  // The next frame's detections; nullopt at the end. An image that does not decode
  // throws Error(kBadInput) (the next call goes on).
  std::optional<HandoverInput> Next() override;
  std::optional<std::vector<ObjectKeypoint>> Keypoints(const HandoverInput& input,
                                                       int object) override;

  // The last frame's: its grab time, file (an image folder), detector box count.
  const StreamFrame& last_frame() const { return frame_; }
  const cv::Mat& last_rgb() const { return rgb_; }  // the last frame in RGB order
  int keypoint_runs() const { return keypoint_runs_; }

 private:
  std::unique_ptr<FrameStream> frames_;
  ObjectClasses classes_;
  HandoverNetworkOptions options_;
  HandTracker hands_;
  ObjectDetector detector_;
  std::map<BoxCategory, std::unique_ptr<BoxKeypointModel>> box_models_;  // loaded on use
  StreamFrame frame_;
  cv::Mat rgb_;
  int keypoint_runs_ = 0;
};

}  // namespace hoikit
