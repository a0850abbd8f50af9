#include "hoikit/markers/aruco_dictionary.h"

#include <map>
#include <opencv2/aruco.hpp>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

const std::map<std::string, int>& Dictionaries() {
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
      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
      {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
      {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
  };
  return kNames;
}

}  // namespace

int ArucoDictionaryId(const std::string& name) {
  const auto it = Dictionaries().find(name);
  if (it == Dictionaries().end()) {
    ThrowBadInput("unknown ArUco dictionary '" + name + "'", {"", 0, "aruco_dictionary"},
                  "use an OpenCV predefined name such as DICT_4X4_250");
  }
  return it->second;
}

int ArucoDictionarySize(const std::string& name) {
  return cv::aruco::getPredefinedDictionary(ArucoDictionaryId(name))->bytesList.rows;
}

int ArucoDictionaryBits(const std::string& name) {
  return cv::aruco::getPredefinedDictionary(ArucoDictionaryId(name))->markerSize;
}

}  // namespace hoikit
