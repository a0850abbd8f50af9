#include "hoikit/pipeline/aruco_detection.h"

#include <opencv2/aruco.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
void ArucoDetectionOptions::Check() const {
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_half_window, refine_half_window >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_max_iterations,
                      refine_max_iterations >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_min_accuracy_px,
                      refine_min_accuracy_px > 0.0);
  ArucoDictionaryId(dictionary);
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
