#include "hoikit/detect/aruco_detection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
namespace {

using Quad = std::vector<cv::Point2f>;

// A marker found, before refinement: its id and corners (full-resolution pixels).
struct Found {
  int id = 0;
  Quad corners;
};

// Runs cv::aruco::detectMarkers on `image` (a window of the full image at `offset`,
// or a downscaled copy), returning the markers and the squares it could not read.
void Search(const cv::Mat& image, const cv::Ptr<cv::aruco::Dictionary>& dictionary,
            const cv::Ptr<cv::aruco::DetectorParameters>& params, const cv::Point2f& offset,
            std::vector<Found>* found, std::vector<Quad>* unread) {
  std::vector<Quad> corners, rejected;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, dictionary, corners, ids, params,
                           unread != nullptr ? cv::OutputArrayOfArrays(rejected)
                                             : cv::noArray());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (cv::Point2f& p : corners[i]) p += offset;
    found->push_back({ids[i], corners[i]});
  }
  if (unread != nullptr) *unread = std::move(rejected);
}

// Whether the marker's cells, sampled on the full image inside `corners` (ArUco
// order), read as `id` in the orientation the corners give: the canonical image at 8
// pixels per cell, binarised by Otsu, each cell's inner part voted (ArUco's own
// reading, done again at full resolution, with its tolerances).
bool ReadsAs(const cv::Mat& gray, const std::array<Eigen::Vector2d, 4>& corners,
             const cv::aruco::Dictionary& dictionary,
             const cv::aruco::DetectorParameters& params, int id) {
  const int border_bits = params.markerBorderBits;
  // As many light border cells as ArUco itself tolerates.
  const int max_border_errors = static_cast<int>(
      dictionary.markerSize * dictionary.markerSize * params.maxErroneousBitsInBorderRate);
  int border_errors = 0;
  constexpr int kPixelsPerCell = 8, kMarginPx = 1;
  const int cells = dictionary.markerSize + 2 * border_bits;
  const float side = static_cast<float>(cells * kPixelsPerCell);
  std::vector<cv::Point2f> src, dst = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  for (const Eigen::Vector2d& c : corners) src.emplace_back(c.x(), c.y());
  cv::Mat canonical, binary;
  cv::warpPerspective(gray, canonical, cv::getPerspectiveTransform(src, dst),
                      cv::Size(cells * kPixelsPerCell, cells * kPixelsPerCell),
                      cv::INTER_LINEAR);
  cv::threshold(canonical, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::Mat bits(dictionary.markerSize, dictionary.markerSize, CV_8UC1);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const cv::Rect cell(x * kPixelsPerCell + kMarginPx, y * kPixelsPerCell + kMarginPx,
                          kPixelsPerCell - 2 * kMarginPx, kPixelsPerCell - 2 * kMarginPx);
      const bool white = 2 * cv::countNonZero(binary(cell)) > cell.area();
      const bool border = x < border_bits || y < border_bits || x >= cells - border_bits ||
                          y >= cells - border_bits;
      if (border) {
        if (white && ++border_errors > max_border_errors) return false;
      } else {
        bits.at<uchar>(y - border_bits, x - border_bits) = white ? 1 : 0;
      }
    }
  }
  int read = -1, rotation = -1;
  return dictionary.identify(bits, read, rotation, 0.6) && read == id && rotation == 0;
}

// The square window (full-resolution pixels, inside the image) around a square of
// the coarse search, `grow` times its size on each side.
cv::Rect RecheckWindow(const Quad& square_px, double grow, const cv::Size& size) {
  const cv::Rect box = cv::boundingRect(square_px);
  const int half = static_cast<int>(std::ceil((0.5 + grow) * std::max(box.width, box.height))) + 8;
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  return cv::Rect(centre.x - half, centre.y - half, 2 * half, 2 * half) &
         cv::Rect(cv::Point(0, 0), size);
}

// The search on the copy halved until it is no wider than options.max_search_width:
// the markers, and in *unread the squares it could not read, in full-resolution pixels.
std::vector<Found> CoarseSearch(const cv::Mat& gray,
                                const cv::Ptr<cv::aruco::Dictionary>& dictionary,
                                const cv::Ptr<cv::aruco::DetectorParameters>& params,
                                int max_width, std::vector<Quad>* unread) {
  cv::Mat coarse = gray;
  int factor = 1;
  while (coarse.cols > max_width) {
    cv::Mat half;
    cv::pyrDown(coarse, half);
    coarse = half;
    factor *= 2;
  }
  std::vector<Found> found;
  Search(coarse, dictionary, params, cv::Point2f(0, 0), &found, unread);
  // A coarse pixel's centre i is the full image's factor * i + (factor - 1) / 2.
  const float shift = 0.5f * static_cast<float>(factor - 1);
  const auto to_full = [&](Quad* q) {
    for (cv::Point2f& p : *q) p = p * static_cast<float>(factor) + cv::Point2f(shift, shift);
  };
  for (Found& f : found) to_full(&f.corners);
  for (Quad& q : *unread) to_full(&q);
  return found;
}

// The windows of RecheckWindow around `squares`, overlapping ones merged.
std::vector<cv::Rect> RecheckWindows(const std::vector<Quad>& squares, double grow,
                                     const cv::Size& size) {
  std::vector<cv::Rect> windows;
  for (const Quad& q : squares) {
    cv::Rect w = RecheckWindow(q, grow, size);
    for (bool merged = true; merged;) {  // a union may reach further windows
      merged = false;
      for (std::size_t i = 0; i < windows.size(); ++i) {
        if ((windows[i] & w).area() == 0) continue;
        w |= windows[i];
        windows.erase(windows.begin() + static_cast<std::ptrdiff_t>(i));
        merged = true;
        break;
      }
    }
    if (w.area() > 0) windows.push_back(w);
  }
  return windows;
}

// The full image searched in `windows`, with the marker sizes ArUco allows on the
// whole image (its limits are fractions of the image's larger side).
std::vector<Found> SearchWindows(const cv::Mat& gray,
                                 const cv::Ptr<cv::aruco::Dictionary>& dictionary,
                                 const cv::aruco::DetectorParameters& params,
                                 const std::vector<cv::Rect>& windows) {
  std::vector<Found> found;
  const double image_side = std::max(gray.cols, gray.rows);
  for (const cv::Rect& w : windows) {
    const cv::Ptr<cv::aruco::DetectorParameters> local =
        cv::makePtr<cv::aruco::DetectorParameters>(params);
    const double scale = image_side / std::max(w.width, w.height);
    local->minMarkerPerimeterRate = params.minMarkerPerimeterRate * scale;
    local->maxMarkerPerimeterRate = params.maxMarkerPerimeterRate * scale;
    Search(gray(w), dictionary, local, cv::Point2f(w.x, w.y), &found, nullptr);
  }
  return found;
}

}  // namespace

void ArucoDetectionOptions::Check() const {
  edges.Check();
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_half_window, refine_half_window >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_max_iterations,
                      refine_max_iterations >= 1);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, refine_min_accuracy_px,
                      refine_min_accuracy_px > 0.0);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, max_search_width,
                      max_search_width == 0 || max_search_width >= 160);
  HOIKIT_CHECK_OPTION(ArucoDetectionOptions, coarse_recheck_window,
                      coarse_recheck_window >= 0.0);
  ArucoDictionaryId(dictionary);
}

namespace {

// Corners of `found` refined as options.refinement says (`subpix_done`: ArUco has
// already run cornerSubPix).
MarkerDetection RefineMarker(const cv::Mat& gray, const Camera* camera, const Found& found,
                       const ArucoDetectionOptions& options,
                       const MarkerEdgeRefinementOptions& edges, bool subpix_done) {
  MarkerDetection detection;
  detection.id = found.id;
  Quad corners = found.corners;
  const auto set = [&] {
    for (int k = 0; k < 4; ++k) {
      detection.corners_px[k] = Eigen::Vector2d(corners[k].x, corners[k].y);
    }
  };
  set();
  if (options.refinement == CornerRefinement::kNone ||
      (options.refinement == CornerRefinement::kSubpix && subpix_done)) {
    return detection;
  }
  if (options.refinement == CornerRefinement::kEdges) {
    const MarkerEdgeRefinement refined =
        RefineMarkerCornersFromEdges(gray, camera, detection.corners_px, edges);
    if (refined.ok) {
      detection.corners_px = refined.corners_px;
      detection.corner_sigma_px = refined.corner_sigma_px;
      return detection;
    }
  }
  cv::cornerSubPix(
      gray, corners, cv::Size(options.refine_half_window, options.refine_half_window),
      cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                       options.refine_max_iterations, options.refine_min_accuracy_px));
  set();
  return detection;
}

// Whether `f` is a marker of `detections` again: the same id, its centre within a
// quarter of the marker's size.
bool AlreadyFound(const std::vector<MarkerDetection>& detections, const Found& f) {
  const Eigen::Vector2d a(f.corners[0].x, f.corners[0].y), b(f.corners[1].x, f.corners[1].y),
      c(f.corners[2].x, f.corners[2].y), d(f.corners[3].x, f.corners[3].y);
  const Eigen::Vector2d centre = 0.25 * (a + b + c + d);
  const double size = (c - a).norm();
  for (const MarkerDetection& other : detections) {
    if (other.id != f.id) continue;
    const Eigen::Vector2d c = 0.25 * (other.corners_px[0] + other.corners_px[1] +
                                      other.corners_px[2] + other.corners_px[3]);
    if ((c - centre).norm() < 0.25 * size) return true;
  }
  return false;
}

}  // namespace

namespace {

// What every search of DetectArucoMarkers* needs: the dictionary, ArUco's parameters
// and the edge refinement's options for them.
struct SearchSetup {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> params;
  MarkerEdgeRefinementOptions edges;
  bool subpix_by_aruco = false;  // ArUco runs cornerSubPix itself
};

SearchSetup MakeSearchSetup(const ArucoDetectionOptions& options, bool coarse) {
  options.Check();
  SearchSetup setup;
  setup.dictionary = cv::aruco::getPredefinedDictionary(
      static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(
          ArucoDictionaryId(options.dictionary)));
  setup.params = cv::aruco::DetectorParameters::create();
  // kEdges starts from the contour polygon's corners: cornerSubPix's can be pulled
  // by pixels towards clutter near a corner, which is what kEdges avoids.
  setup.subpix_by_aruco = !coarse && options.refinement == CornerRefinement::kSubpix;
  setup.params->cornerRefinementMethod = setup.subpix_by_aruco
                                             ? cv::aruco::CORNER_REFINE_SUBPIX
                                             : cv::aruco::CORNER_REFINE_NONE;
  setup.params->cornerRefinementWinSize = options.refine_half_window;
  setup.params->cornerRefinementMaxIterations = options.refine_max_iterations;
  setup.params->cornerRefinementMinAccuracy = options.refine_min_accuracy_px;
  setup.edges = options.edges;
  setup.edges.cells = setup.dictionary->markerSize + 2 * setup.params->markerBorderBits;
  return setup;
}

}  // namespace

std::vector<MarkerDetection> DetectArucoMarkers(const cv::Mat& gray,
                                                const ArucoDetectionOptions& options,
                                                const Camera* camera) {
  const bool coarse = options.refinement != CornerRefinement::kNone &&
                      options.max_search_width > 0 &&
                      gray.cols > options.max_search_width;
  const SearchSetup setup = MakeSearchSetup(options, coarse);
  const auto& [dictionary, params, edges, subpix_by_aruco] = setup;

  std::vector<Quad> recheck;
  std::vector<Found> found;
  if (coarse) {
    found = CoarseSearch(gray, dictionary, params, options.max_search_width, &recheck);
  } else {
    Search(gray, dictionary, params, cv::Point2f(0, 0), &found, nullptr);
  }
  std::vector<MarkerDetection> detections;
  for (const Found& f : found) {
    MarkerDetection d = RefineMarker(gray, camera, f, options, edges, subpix_by_aruco);
    if (coarse && !ReadsAs(gray, d.corners_px, *dictionary, *params, d.id)) {
      recheck.push_back(f.corners);  // misread at half size, or not a marker
      continue;
    }
    detections.push_back(d);
  }
  if (coarse && !recheck.empty()) {
    const std::vector<cv::Rect> windows =
        RecheckWindows(recheck, options.coarse_recheck_window, gray.size());
    for (const Found& f : SearchWindows(gray, dictionary, *params, windows)) {
      if (AlreadyFound(detections, f)) continue;
      detections.push_back(RefineMarker(gray, camera, f, options, edges, false));
    }
  }
  return detections;
}

std::vector<MarkerDetection> DetectArucoMarkersInWindow(
    const cv::Mat& gray, const cv::Rect& window, const ArucoDetectionOptions& options,
    const Camera* camera) {
  const cv::Rect inside = window & cv::Rect(0, 0, gray.cols, gray.rows);
  if (inside.area() == 0) return {};
  // At full resolution whatever max_search_width says: a window is small already.
  const SearchSetup setup = MakeSearchSetup(options, false);
  std::vector<MarkerDetection> detections;
  for (const Found& f : SearchWindows(gray, setup.dictionary, *setup.params, {inside})) {
    detections.push_back(
        RefineMarker(gray, camera, f, options, setup.edges, setup.subpix_by_aruco));
  }
  return detections;
}

std::vector<MarkerDetection> LocateArucoMarkersCoarsely(
    const cv::Mat& gray, int max_width, const ArucoDetectionOptions& options) {
  HOIKIT_CHECK_OPTION(LocateArucoMarkersCoarsely, max_width, max_width >= 160);
  const SearchSetup setup = MakeSearchSetup(options, true);
  std::vector<Quad> unread;
  std::vector<MarkerDetection> located;
  for (const Found& f :
       CoarseSearch(gray, setup.dictionary, setup.params, max_width, &unread)) {
    MarkerDetection& d = located.emplace_back();
    d.id = f.id;
    for (int k = 0; k < 4; ++k)
      d.corners_px[k] = Eigen::Vector2d(f.corners[k].x, f.corners[k].y);
  }
  return located;
}

}  // namespace hoikit
