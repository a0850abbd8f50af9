#include "hoikit/pipeline/aruco_detection.h"

#include <map>
#include <opencv2/aruco.hpp>

#include "hoikit/core/check.h"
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
  };
  return kNames;
}

}  // namespace

void ArucoDetectionOptions::Check() const {
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_half_window, refine_half_window >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_max_iterations,
                      refine_max_iterations >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_min_accuracy_px,
                      refine_min_accuracy_px > 0.0);
  ArucoDictionaryId(dictionary);
}

int ArucoDictionaryId(const std::string& name) {
  const auto it = Dictionaries().find(name);
  if (it == Dictionaries().end()) {
    ThrowBadInput("unknown ArUco dictionary '" + name + "'", {"", 0, "aruco_dictionary"},
                  "use an OpenCV predefined name such as DICT_4X4_250");
  }
  return it->second;
}

std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options) {
  options.Check();
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(
      static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(
          ArucoDictionaryId(options.dictionary)));
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params->cornerRefinementWinSize = options.refine_half_window;
  params->cornerRefinementMaxIterations = options.refine_max_iterations;
  params->cornerRefinementMinAccuracy = options.refine_min_accuracy_px;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dictionary, corners, ids, params);
  std::vector<MarkerDetection> detections(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    detections[i].id = ids[i];
    for (int k = 0; k < 4; ++k) {
      detections[i].corners_px[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
    }
  }
  return detections;
}

}  // namespace hoikit
