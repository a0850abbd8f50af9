// The object perception benchmark: what a frame's detection + 9 box keypoints + pose
// cost against the two networks' bare OpenCV DNN inference, measured in the same run
// (absolute times differ between machines, the ratio does not much), and what the
// proximity gate saves by not running the keypoint model and the pose on the frames it
// rules out.
//
//   build/bench/hoikit_object_bench [ROUNDS] [GATED_FRACTION]
//
// The frame is the espresso-cup photograph (tests/data/objects/coffee_300x200.jpg)
// scaled to 640x480. Each round times, one after the other on the same frame:
//   bare      ObjectDetector::Infer + BoxKeypointModel::Infer (the networks alone:
//             input blob and forward pass);
//   frame     BoxTracker::Process in still-image mode (detector, decoding, NMS, crop,
//             keypoint model, decoding) + EstimateKeypointPose on the 9 keypoints;
//   tracked   the same in video mode: the detector is skipped while the object is
//             tracked from the previous frame's keypoints.
// Medians over the rounds (default 30) make the ratio robust to other load. The gate's
// saving: with GATED_FRACTION of the frames gated (default 0.55, the share of
// `hoikit simulate handover`'s default session that `hoikit handover` gates: 447 of
// 813 frames), a frame costs detector + fraction x (keypoints + pose).
// OpenCV's threads: 2, or $HOIKIT_BENCH_THREADS. Needs the converted models.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hoikit/detect/box_tracker.h"
#include "hoikit/detect/object_model_files.h"
#include "hoikit/object_pose/box_keypoints.h"
#include "hoikit/object_pose/keypoint_pose.h"
#include "hoikit/object_pose/object_classes.h"

namespace hoikit {
namespace {

double Seconds(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int Run(int rounds, double gated_fraction) {
  const char* threads = std::getenv("HOIKIT_BENCH_THREADS");
  cv::setNumThreads(threads ? std::atoi(threads) : 2);
  const char* root = std::getenv("HOIKIT_SOURCE_DIR");
  const auto path = std::filesystem::path(root ? root : HOIKIT_SOURCE_DIR) /
                    "tests/data/objects/coffee_300x200.jpg";
  cv::Mat bgr = cv::imread(path.string());
  if (bgr.empty()) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  cv::Mat rgb;
  cv::resize(bgr, bgr, cv::Size(640, 480), 0, 0, cv::INTER_LINEAR);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);

  const ObjectModelFiles files = FindObjectModels({}, BoxCategory::kCup);
  ObjectDetector detector(files.detector, {});
  BoxKeypointModel keypoint_model(files.keypoints);
  BoxTrackerOptions still;
  still.track = false;
  BoxTracker still_tracker(still);
  BoxTracker video_tracker(BoxTrackerOptions{});
  const double f = 0.5 * rgb.cols / std::tan(30.0 * M_PI / 180.0);
  const Camera camera = Camera::Pinhole(CameraModel::kOpenCV, rgb.cols, rgb.rows, f, f,
                                        0.5 * rgb.cols - 0.5, 0.5 * rgb.rows - 0.5);
  const std::vector<Eigen::Vector3d> box = BoxKeypointsInObject(DefaultObjectClasses().at("cup"));

  const std::vector<ObjectBox> boxes = detector.Detect(rgb);
  if (boxes.empty()) {
    std::fprintf(stderr, "the detector finds no object in %s\n", path.c_str());
    return 1;
  }
  const CropRegion crop = BoxKeypointCrop(boxes[0]);
  std::vector<double> det, kp, frame, tracked, pose;
  bool posed = true;
  for (int r = -3; r < rounds; ++r) {  // three warm-up rounds
    const double d = Seconds([&] { detector.Infer(rgb); });
    const double k = Seconds([&] { keypoint_model.Infer(rgb, crop); });
    double p = 0.0;
    const double full = Seconds([&] {
      const BoxTrackerFrame out = still_tracker.Process(rgb);
      p = Seconds([&] {
        if (!out.object) return;
        posed = posed && EstimateKeypointPose(camera, box,
                                              KeypointsWithPresence(out.object->image,
                                                                    out.object->presence))
                             .ok();
      });
    });
    const double t = Seconds([&] {
      const BoxTrackerFrame out = video_tracker.Process(rgb);
      if (out.object) {
        EstimateKeypointPose(camera, box,
                             KeypointsWithPresence(out.object->image, out.object->presence));
      }
    });
    if (r < 0) continue;
    det.push_back(d);
    kp.push_back(k);
    frame.push_back(full);
    tracked.push_back(t);
    pose.push_back(p);
  }
  const double bare = Median(det) + Median(kp);
  const double ms = 1e3;
  std::printf("object perception on a 640x480 frame, %d rounds, medians (%d OpenCV threads)\n",
              rounds, cv::getNumThreads());
  std::printf("  bare detector inference        %8.2f ms\n", Median(det) * ms);
  std::printf("  bare keypoint model inference  %8.2f ms\n", Median(kp) * ms);
  std::printf("  frame: detect + keypoints + pose %8.2f ms (pose %.2f ms%s)\n",
              Median(frame) * ms, Median(pose) * ms, posed ? "" : ", SOME POSES FAILED");
  std::printf("  ratio frame / bare             %8.3f   (target <= 1.15)\n",
              Median(frame) / bare);
  std::printf("  tracked frame (no detector)    %8.2f ms, %.1f frames/s\n",
              Median(tracked) * ms, 1.0 / Median(tracked));
  const double ungated = Median(frame);
  const double gated = Median(frame) - (1.0 - gated_fraction) * (Median(frame) - Median(det));
  std::printf("  every frame through the keypoint model: %.1f frames/s\n", 1.0 / ungated);
  std::printf("  gated (%.0f %% of frames reach it):      %.1f frames/s, %.0f %% of the time saved\n",
              100.0 * gated_fraction, 1.0 / gated, 100.0 * (1.0 - gated / ungated));
  return 0;
}

}  // namespace
}  // namespace hoikit

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 30;
  const double gated = argc > 2 ? std::atof(argv[2]) : 447.0 / 813.0;
  if (rounds < 1 || !(gated >= 0.0 && gated <= 1.0)) {
    std::fprintf(stderr, "usage: hoikit_object_bench [ROUNDS >= 1] [GATED_FRACTION in [0, 1]]\n");
    return 2;
  }
  return hoikit::Run(rounds, gated);
}
