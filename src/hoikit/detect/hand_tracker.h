// Hands in images and video: MediaPipe Hands' pipeline (hand_landmark_tracking_cpu)
// on OpenCV DNN. A frame's hands come from the landmark model run on one crop per
// hand; the crops come from the previous frame's landmarks while a hand is tracked,
// and from the palm detector on the first frame and when hands are missing.
//
// Handedness: the model answers as if the image were mirrored (a selfie view). For a
// camera image as it is (options.mirrored = false) the side is swapped, so `side` is
// the person's own left or right hand.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "hoikit/detect/landmark_model.h"
#include "hoikit/detect/model_files.h"
#include "hoikit/detect/palm_detector.h"
#include "hoikit/hand/keypoints.h"

namespace hoikit {

struct HandTrackerOptions {
  ModelComplexity complexity = ModelComplexity::kFull;
  std::filesystem::path models_dir;  // empty = DefaultModelsDir()
  int max_hands = 2;                 // at most this many hands per frame
  // Palm probability for a new hand (MediaPipe min_detection_confidence).
  double min_detection_score = 0.5;
  // Presence probability below which a hand is dropped (min_tracking_confidence).
  double min_presence = 0.5;
  // true: video; the next crop comes from this frame's landmarks. false: every frame
  // is a new image (MediaPipe static_image_mode).
  bool track = true;
  // While fewer than max_hands hands are tracked, the palm detector looks for new ones
  // on every `search_interval`-th frame (1 = every frame, as MediaPipe does); with no
  // hand tracked it runs on every frame.
  int search_interval = 5;
  // IoU of crops above which a palm detection is the same hand as a tracked one, and
  // two tracked hands are one (MediaPipe min_similarity_threshold).
  double same_hand_iou = 0.5;
  bool mirrored = false;  // the input is a mirrored (selfie) view

  void Check() const;
};

// What one frame cost.
struct HandTrackerFrameStats {
  bool ran_palm_detector = false;
  int landmark_runs = 0;
  int tracked_hands = 0;  // hands that came from the previous frame's landmarks
};

class HandTracker {
 public:
  // Loads both models; throws Error(kBadInput) when a model is missing, saying how to
  // create it.
  explicit HandTracker(const HandTrackerOptions& options);

  // The hands in `bgr` (8-bit, 3 channels, OpenCV's BGR order, as cv::imread gives),
  // best first. Keypoints in image pixels with the hand's presence as their score
  // (0 outside the image, see ToHandDetection); world landmarks in metres.
  std::vector<HandDetection> Process(const cv::Mat& bgr);

  // Forgets tracked hands (the next frame is a new scene).
  void Reset();

  const HandTrackerFrameStats& last_frame_stats() const { return stats_; }
  const HandTrackerOptions& options() const { return options_; }

  // The landmark crops of the last frame's hands, for drawing.
  const std::vector<HandLandmarks>& last_landmarks() const { return last_; }

 private:
  HandTrackerOptions options_;
  PalmDetector palm_detector_;
  LandmarkModel landmark_model_;
  std::vector<CropRegion> tracked_;  // crops for the next frame
  std::vector<HandLandmarks> last_;
  HandTrackerFrameStats stats_;
  long frames_since_search_ = 0;
};

// A HandDetection (hand/keypoints.h) from landmarks: side from the model's handedness
// (swapped unless `mirrored`), score = presence. A keypoint that the model places
// outside the image (a hand partly out of view) gets score 0, "not detected", and its
// position clamped to the image, so that files hold only pixels in the image.
HandDetection ToHandDetection(const HandLandmarks& landmarks, bool mirrored,
                              cv::Size image_size);

}  // namespace hoikit
