#include "hoikit/detect/aruco_detection.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
void ArucoDetectionOptions::Check() const {
  edges.Check();
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_half_window, refine_half_window >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_max_iterations,
                      refine_max_iterations >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_min_accuracy_px,
                      refine_min_accuracy_px > 0.0);
  ArucoDictionaryId(dictionary);
}

std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options,
                                                const Camera* camera) {
  options.Check();
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(
      static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(
          ArucoDictionaryId(options.dictionary)));
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  // kEdges starts from the contour polygon's corners: cornerSubPix's can be pulled
  // by pixels towards clutter near a corner, which is what kEdges avoids.
  params->cornerRefinementMethod = options.refinement == CornerRefinement::kSubpix
                                       ? cv::aruco::CORNER_REFINE_SUBPIX
                                       : cv::aruco::CORNER_REFINE_NONE;
  params->cornerRefinementWinSize = options.refine_half_window;
  params->cornerRefinementMaxIterations = options.refine_max_iterations;
  params->cornerRefinementMinAccuracy = options.refine_min_accuracy_px;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dictionary, corners, ids, params);
  MarkerEdgeRefinementOptions edges = options.edges;
  edges.cells = dictionary->markerSize + 2 * params->markerBorderBits;
  std::vector<MarkerDetection> detections(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    detections[i].id = ids[i];
    for (int k = 0; k < 4; ++k) {
      detections[i].corners_px[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
    }
    if (options.refinement != CornerRefinement::kEdges) continue;
    const MarkerEdgeRefinement refined =
        RefineMarkerCornersFromEdges(gray, camera, detections[i].corners_px, edges);
    if (refined.ok) {
      detections[i].corners_px = refined.corners_px;
      detections[i].corner_sigma_px = refined.corner_sigma_px;
      continue;
    }
    cv::cornerSubPix(
        gray, corners[i],
        cv::Size(options.refine_half_window, options.refine_half_window),
        cv::Size(-1, -1),
        cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                         options.refine_max_iterations, options.refine_min_accuracy_px));
    for (int k = 0; k < 4; ++k) {
      detections[i].corners_px[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
    }
  }
  return detections;
}

}  // namespace hoikit
