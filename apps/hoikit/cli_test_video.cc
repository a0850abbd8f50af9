// Writes a short MJPG .avi for the CLI tests of the live commands: a photograph moving
// slowly (acquire/testing/test_video.h).
// Usage: hoikit_test_video OUT.avi FRAMES PHOTO [WIDTH HEIGHT]   (default: the photo's size)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/acquire/testing/test_video.h"

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: %s OUT.avi FRAMES PHOTO [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const cv::Mat photo = cv::imread(argv[3]);
  if (photo.empty()) {
    std::fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[3]);
    return 3;
  }
  const cv::Size size =
      argc == 6 ? cv::Size(std::atoi(argv[4]), std::atoi(argv[5])) : photo.size();
  try {
    hoikit::testing::WriteMjpgVideo(
        argv[1], hoikit::testing::MovingPhotoFrames(photo, std::atoi(argv[2]), size));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 4;
  }
  return 0;
}
