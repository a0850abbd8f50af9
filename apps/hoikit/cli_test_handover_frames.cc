// Writes the frames of the CLI test of `hoikit handover --images DIR --depth DIR`: a hand
// photo with an object photo pasted where the hand holds it (resized to WIDTH pixels
// wide, its top-left corner at X, Y), FRAMES times as DIR/NNNNNN.jpg (JPEG quality 95),
// and beside each an aligned depth image DEPTH/NNNNNN.png of the photo's size, 16-bit
// millimetres (the RealSense convention, io/handover/depth_png.h): OBJECT_MM on the
// pasted object, DEPTH_MM everywhere else. Usage: hoikit_test_handover_frames HAND OBJECT
// X Y WIDTH FRAMES DEPTH_MM OBJECT_MM OUT DEPTH
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 11) {
    std::fprintf(stderr,
                 "usage: %s HAND OBJECT X Y WIDTH FRAMES DEPTH_MM OBJECT_MM OUT DEPTH\n",
                 argv[0]);
    return 2;
  }
  cv::Mat hand = cv::imread(argv[1]);
  const cv::Mat object = cv::imread(argv[2]);
  if (hand.empty() || object.empty()) {
    std::fprintf(stderr, "%s: cannot read %s or %s\n", argv[0], argv[1], argv[2]);
    return 3;
  }
  const int x = std::atoi(argv[3]), y = std::atoi(argv[4]), width = std::atoi(argv[5]);
  const int frames = std::atoi(argv[6]), depth_mm = std::atoi(argv[7]);
  const int object_mm = std::atoi(argv[8]);
  cv::Mat pasted;
  cv::resize(object, pasted, cv::Size(width, width * object.rows / object.cols), 0, 0,
             cv::INTER_AREA);
  const cv::Rect where(x, y, pasted.cols, pasted.rows);
  if ((where & cv::Rect(0, 0, hand.cols, hand.rows)) != where) {
    std::fprintf(stderr, "%s: the object does not fit in the hand photo\n", argv[0]);
    return 2;
  }
  pasted.copyTo(hand(where));
  cv::Mat depth(hand.rows, hand.cols, CV_16UC1, cv::Scalar(depth_mm));
  depth(where).setTo(cv::Scalar(object_mm));
  std::filesystem::create_directories(argv[9]);
  std::filesystem::create_directories(argv[10]);
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d", i);
    const std::string stem(name);
    if (!cv::imwrite(std::string(argv[9]) + "/" + stem + ".jpg", hand,
                     {cv::IMWRITE_JPEG_QUALITY, 95}) ||
        !cv::imwrite(std::string(argv[10]) + "/" + stem + ".png", depth)) {
      std::fprintf(stderr, "%s: cannot write frame %d\n", argv[0], i);
      return 4;
    }
  }
  return 0;
}
