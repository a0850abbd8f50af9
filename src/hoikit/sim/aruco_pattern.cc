#include "hoikit/sim/aruco_pattern.h"

#include <opencv2/aruco.hpp>

#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {

int DictionarySize(const std::string& dictionary) {
  return cv::aruco::getPredefinedDictionary(ArucoDictionaryId(dictionary))
      ->bytesList.rows;
}

std::vector<std::uint8_t> ArucoCells(const std::string& dictionary, int id, int* cells) {
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(ArucoDictionaryId(dictionary));
  if (id < 0 || id >= dict->bytesList.rows) {
    ThrowUsage("marker id " + std::to_string(id) + " is outside " + dictionary);
  }
  const int n = dict->markerSize + 2;
  cv::Mat image;
  // One pixel per cell: drawMarker's output is exactly the cell pattern.
  dict->drawMarker(id, n, image, 1);
  std::vector<std::uint8_t> bits(n * n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) bits[r * n + c] = image.at<std::uint8_t>(r, c) > 127;
  }
  *cells = n;
  return bits;
}

MarkerPatch MakeMarkerPatch(const std::string& dictionary, int id, double u0, double v0,
                            double side, double margin) {
  MarkerPatch m;
  m.id = id;
  m.u0 = u0;
  m.v0 = v0;
  m.side = side;
  m.margin = margin;
  m.bits = ArucoCells(dictionary, id, &m.cells);
  return m;
}

}  // namespace hoikit
