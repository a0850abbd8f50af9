#include "hoikit/detect/hand_tracker.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/detect/hand_region.h"

namespace hoikit {
namespace {

PalmDetectorOptions PalmOptions(const HandTrackerOptions& options) {
  options.Check();
  PalmDetectorOptions palm;
  palm.min_score = options.min_detection_score;
  return palm;
}

bool OverlapsAny(const CropRegion& region, const std::vector<CropRegion>& others,
                 double iou) {
  return std::any_of(others.begin(), others.end(),
                     [&](const CropRegion& o) { return BoxIou(region, o) > iou; });
}

}  // namespace

void HandTrackerOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandTrackerOptions, max_hands, max_hands >= 1);
  HOIKIT_CHECK_OPTION(HandTrackerOptions, min_detection_score,
                      min_detection_score >= 0.0 && min_detection_score <= 1.0);
  HOIKIT_CHECK_OPTION(HandTrackerOptions, min_presence,
                      min_presence >= 0.0 && min_presence <= 1.0);
  HOIKIT_CHECK_OPTION(HandTrackerOptions, search_interval, search_interval >= 1);
  HOIKIT_CHECK_OPTION(HandTrackerOptions, same_hand_iou,
                      same_hand_iou > 0.0 && same_hand_iou < 1.0);
}

HandTracker::HandTracker(const HandTrackerOptions& options)
    : options_(options),
      palm_detector_(FindHandModels(options.models_dir, options.complexity).palm_detector,
                     PalmOptions(options)),
      landmark_model_(FindHandModels(options.models_dir, options.complexity).landmarks) {}

void HandTracker::Reset() {
  tracked_.clear();
  last_.clear();
  frames_since_search_ = 0;
}

std::vector<HandDetection> HandTracker::Process(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  stats_ = {};
  if (!options_.track) tracked_.clear();
  std::vector<CropRegion> crops = tracked_;
  stats_.tracked_hands = static_cast<int>(crops.size());

  const int max_hands = options_.max_hands;
  const bool missing = static_cast<int>(crops.size()) < max_hands;
  ++frames_since_search_;
  if (missing && (crops.empty() || frames_since_search_ >= options_.search_interval)) {
    frames_since_search_ = 0;
    stats_.ran_palm_detector = true;
    for (const PalmDetection& palm : palm_detector_.Detect(rgb)) {
      if (static_cast<int>(crops.size()) >= max_hands) break;
      const CropRegion region = HandRegionFromPalm(palm);
      // A palm on a hand already tracked keeps the tracked crop (MediaPipe's
      // association keeps the element of the later stream, the previous rects).
      if (!OverlapsAny(region, crops, options_.same_hand_iou)) crops.push_back(region);
    }
  }

  last_.clear();
  tracked_.clear();
  for (const CropRegion& region : crops) {
    HandLandmarks lm = landmark_model_.Run(rgb, region);
    ++stats_.landmark_runs;
    if (lm.presence < options_.min_presence) continue;
    std::array<Eigen::Vector2d, kNumHandKeypoints> xy;
    for (int i = 0; i < kNumHandKeypoints; ++i) xy[i] = lm.image[i].head<2>();
    const CropRegion next = HandRegionFromLandmarks(xy);
    // Two crops that converged on one hand: keep the first (the tracked one).
    if (OverlapsAny(next, tracked_, options_.same_hand_iou)) continue;
    tracked_.push_back(next);
    last_.push_back(std::move(lm));
  }

  std::vector<HandDetection> hands;
  for (const HandLandmarks& lm : last_)
    hands.push_back(ToHandDetection(lm, options_.mirrored, bgr.size()));
  if (!options_.track) tracked_.clear();
  return hands;
}

HandDetection ToHandDetection(const HandLandmarks& lm, bool mirrored,
                              cv::Size image_size) {
  HandDetection hand;
  const bool left_in_mirror = lm.left_if_mirrored > 0.5;
  // Mirrored input: the model's label is the side. Camera input: the mirror image of
  // a left hand is a right hand.
  const bool left = mirrored ? left_in_mirror : !left_in_mirror;
  hand.side = left ? HandSide::kLeft : HandSide::kRight;
  hand.score = lm.presence;
  std::array<Eigen::Vector3d, kNumHandKeypoints> world;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    const Eigen::Vector2d p = lm.image[i].head<2>();
    const Eigen::Vector2d inside =
        p.cwiseMax(Eigen::Vector2d::Zero())
            .cwiseMin(Eigen::Vector2d(image_size.width - 1, image_size.height - 1));
    hand.keypoints[i].pixel = inside;
    hand.keypoints[i].score = inside == p ? lm.presence : 0.0;
    world[i] = lm.world[i];
  }
  hand.world = world;
  return hand;
}

}  // namespace hoikit
