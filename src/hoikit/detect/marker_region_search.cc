#include "hoikit/detect/marker_region_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

// Body index of every id of interest.
std::map<int, int> BodyOfId(const std::vector<std::vector<int>>& bodies) {
  std::map<int, int> body_of_id;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (int id : bodies[b]) body_of_id[id] = static_cast<int>(b);
  }
  return body_of_id;
}

// The previous markers' bounding box grown by the margin, inside the image; empty
// when no marker is of interest.
cv::Rect SearchRegion(const std::vector<MarkerDetection>& previous,
                      const std::map<int, int>& body_of_id,
                      const MarkerRegionSearchOptions& options, const cv::Size& size) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const MarkerDetection& d : previous) {
    if (!body_of_id.contains(d.id)) continue;
    for (const Eigen::Vector2d& p : d.corners_px) {
      x0 = std::min(x0, p.x());
      y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    }
  }
  if (!(x1 >= x0 && y1 >= y0)) return {};
  const double grow = std::max(static_cast<double>(options.margin_px),
                               options.margin_fraction * std::max(x1 - x0, y1 - y0));
  const int left = static_cast<int>(std::floor(x0 - grow)),
            top = static_cast<int>(std::floor(y0 - grow)),
            right = static_cast<int>(std::ceil(x1 + grow)) + 1,
            bottom = static_cast<int>(std::ceil(y1 + grow)) + 1;
  return cv::Rect(left, top, right - left, bottom - top) &
         cv::Rect(cv::Point(0, 0), size);
}

// Whether `p` is in the image but not well inside the region: within guard_px of a
// region side that is not the image's border, or beyond it.
bool NearRegionSide(const Eigen::Vector2d& p, const cv::Rect& region,
                    const cv::Size& size, int guard_px) {
  if (p.x() < 0 || p.y() < 0 || p.x() > size.width - 1 || p.y() > size.height - 1) {
    return false;  // out of view: no search would find it
  }
  const double guard = guard_px;
  const bool left_ok = region.x == 0 || p.x() >= region.x + guard;
  const bool top_ok = region.y == 0 || p.y() >= region.y + guard;
  const bool right_ok = region.x + region.width == size.width ||
                        p.x() <= region.x + region.width - 1 - guard;
  const bool bottom_ok = region.y + region.height == size.height ||
                         p.y() <= region.y + region.height - 1 - guard;
  return !(left_ok && top_ok && right_ok && bottom_ok);
}

const MarkerDetection* FindId(const std::vector<MarkerDetection>& markers, int id) {
  for (const MarkerDetection& d : markers) {
    if (d.id == id) return &d;
  }
  return nullptr;
}

// Why the region's markers may miss one, or empty when they cannot.
std::string RegionShortfall(const std::vector<MarkerDetection>& previous,
                            const std::vector<MarkerDetection>& found,
                            const std::map<int, int>& body_of_id, std::size_t num_bodies,
                            const cv::Rect& region, const cv::Size& size, int guard_px) {
  // Each body's mean corner shift over its markers found in both images.
  std::vector<Eigen::Vector2d> shift(num_bodies, Eigen::Vector2d::Zero());
  std::vector<int> common(num_bodies, 0);
  for (const MarkerDetection& d : found) {
    const auto body = body_of_id.find(d.id);
    if (body == body_of_id.end()) continue;
    for (const Eigen::Vector2d& p : d.corners_px) {
      if (NearRegionSide(p, region, size, guard_px)) {
        return "marker " + std::to_string(d.id) + " at the region's side";
      }
    }
    if (const MarkerDetection* before = FindId(previous, d.id)) {
      for (int k = 0; k < 4; ++k) {
        shift[body->second] += 0.25 * (d.corners_px[k] - before->corners_px[k]);
      }
      ++common[body->second];
    }
  }
  for (const MarkerDetection& d : previous) {
    const auto body = body_of_id.find(d.id);
    if (body == body_of_id.end()) continue;
    if (FindId(found, d.id) != nullptr || common[body->second] == 0) continue;
    const Eigen::Vector2d moved = shift[body->second] / common[body->second];
    for (const Eigen::Vector2d& p : d.corners_px) {
      if (NearRegionSide(p + moved, region, size, guard_px)) {
        return "marker " + std::to_string(d.id) + " missing, moved to the region's side";
      }
    }
  }
  return "";
}

// Whether a body of interest has no marker among `markers`: `seen_before` only, the
// bodies that have one among `previous`.
bool BodyMissing(const std::vector<MarkerDetection>& previous,
                 const std::vector<MarkerDetection>& markers,
                 const std::map<int, int>& body_of_id, std::size_t num_bodies,
                 bool seen_before) {
  std::vector<char> before(num_bodies, !seen_before), now(num_bodies, 0);
  for (const MarkerDetection& d : previous) {
    if (const auto b = body_of_id.find(d.id); b != body_of_id.end())
      before[b->second] = 1;
  }
  for (const MarkerDetection& d : markers) {
    if (const auto b = body_of_id.find(d.id); b != body_of_id.end()) now[b->second] = 1;
  }
  for (std::size_t b = 0; b < num_bodies; ++b) {
    if (before[b] && !now[b]) return true;
  }
  return false;
}

// The markers of interest that *markers lacks: located on the whole image at reduced
// size, then searched for at full resolution in a window around each body's (grown as
// the region is), and added to *markers. Returns how many were added.
int LookOut(const cv::Mat& gray, const std::map<int, int>& body_of_id,
            const MarkerRegionSearchOptions& region_options,
            const ArucoDetectionOptions& options, const Camera* camera,
            std::vector<MarkerDetection>* markers) {
  const auto known = [&](int id) { return FindId(*markers, id) != nullptr; };
  std::vector<MarkerDetection> outside;
  for (const MarkerDetection& d :
       LocateArucoMarkersCoarsely(gray, region_options.lookout_width, options)) {
    if (body_of_id.contains(d.id) && !known(d.id)) outside.push_back(d);
  }
  // One window per body, around all of its markers located (a window around each alone
  // could cut its neighbours).
  std::map<int, std::vector<MarkerDetection>> by_body;
  for (const MarkerDetection& d : outside) by_body[body_of_id.at(d.id)].push_back(d);
  int added = 0;
  for (const auto& [body, located] : by_body) {
    const cv::Rect window =
        SearchRegion(located, body_of_id, region_options, gray.size());
    for (MarkerDetection& m : DetectArucoMarkersInWindow(gray, window, options, camera)) {
      if (!body_of_id.contains(m.id) || known(m.id)) continue;
      markers->push_back(std::move(m));
      ++added;
    }
  }
  return added;
}

}  // namespace

void MarkerRegionSearchOptions::Check() const {
  HOIKIT_CHECK_OPTION(MarkerRegionSearchOptions, margin_fraction,
                      std::isfinite(margin_fraction) && margin_fraction >= 0.0);
  HOIKIT_CHECK_OPTION(MarkerRegionSearchOptions, margin_px, margin_px >= 0);
  HOIKIT_CHECK_OPTION(MarkerRegionSearchOptions, guard_px, guard_px >= 12);
  HOIKIT_CHECK_OPTION(MarkerRegionSearchOptions, guard_px, guard_px < margin_px + 1);
  HOIKIT_CHECK_OPTION(MarkerRegionSearchOptions, lookout_width,
                      lookout_width == 0 || lookout_width >= 160);
}

MarkerRegionSearch DetectArucoMarkersNear(const cv::Mat& gray,
                                          const std::vector<MarkerDetection>& previous,
                                          const std::vector<std::vector<int>>& bodies,
                                          const MarkerRegionSearchOptions& region_options,
                                          const ArucoDetectionOptions& options,
                                          const Camera* camera) {
  region_options.Check();
  MarkerRegionSearch search;
  const std::map<int, int> body_of_id = BodyOfId(bodies);
  if (region_options.enabled) {
    search.region = SearchRegion(previous, body_of_id, region_options, gray.size());
  }
  if (search.region.area() == 0) {
    search.reason = region_options.enabled ? "no marker of interest in the previous image"
                                           : "region search off";
  } else if (search.region.area() == gray.cols * gray.rows) {
    search.reason = "the region is the whole image";
  } else {
    search.markers = DetectArucoMarkersInWindow(gray, search.region, options, camera);
    search.reason = RegionShortfall(previous, search.markers, body_of_id, bodies.size(),
                                    search.region, gray.size(), region_options.guard_px);
    if (search.reason.empty() && region_options.lookout_width > 0 &&
        BodyMissing(previous, search.markers, body_of_id, bodies.size(), false)) {
      search.looked_out = true;
      search.found_outside =
          LookOut(gray, body_of_id, region_options, options, camera, &search.markers);
    } else if (search.reason.empty() &&
               BodyMissing(previous, search.markers, body_of_id, bodies.size(), true)) {
      search.reason = "a body of the previous image not in the region";
    }
    search.whole_image = !search.reason.empty();
  }
  if (search.whole_image) search.markers = DetectArucoMarkers(gray, options, camera);
  return search;
}

}  // namespace hoikit
