#include "hoikit/sim/aruco_pattern.h"

#include <map>
#include <opencv2/aruco.hpp>

#include "hoikit/core/error.h"

namespace hoikit::sim {
namespace {

int DictionaryEnum(const std::string& name) {
  static const std::map<std::string, int> kNames = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
      {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
  };
  const auto it = kNames.find(name);
  if (it == kNames.end()) {
    ThrowUsage("unknown ArUco dictionary '" + name + "'",
               "use one of DICT_{4X4,5X5,6X6}_{50,100,250,1000}");
  }
  return it->second;
}

}  // namespace

int DictionarySize(const std::string& dictionary) {
  return cv::aruco::getPredefinedDictionary(DictionaryEnum(dictionary))->bytesList.rows;
}

std::vector<std::uint8_t> ArucoCells(const std::string& dictionary, int id, int* cells) {
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(DictionaryEnum(dictionary));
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

}  // namespace hoikit::sim
