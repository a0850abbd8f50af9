// MarkerMap: the square fiducial markers fixed on a rigid body (the acquisition box,
// the test object) or on the parts of a multi-part body (the gripper's fingertips),
// with each marker's four corners in the body's frame. Read from / written to the
// marker-map CSV by io/marker_map_csv.h (docs/formats.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct Marker {
  int id = -1;  // ArUco id in the session's dictionary, >= 0
  // Empty for a single body; for a multi-part body the part's name (e.g. "thumb"), the
  // frame the corners are expressed in.
  std::string part;
  // Corners in ArUco order as seen facing the marker: top-left, top-right,
  // bottom-right, bottom-left; metres, in the body's (part's) frame.
  std::array<Eigen::Vector3d, 4> corners_in_body;

  // Side length estimated from the corners (mean of the four edges), metres.
  double Side() const;
  // Centre of the four corners, in the body's frame.
  Eigen::Vector3d Center() const;
};

// Corners, in ArUco order, of a square marker of side `side_m` whose own frame is
// `body_from_marker`. The marker frame is OpenCV ArUco's: origin at the centre, x to the
// right and y up as seen facing the marker, z out of the marker towards the viewer, so
// the corners are (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0).
std::array<Eigen::Vector3d, 4> SquareMarkerCorners(double side_m,
                                                   const Rigid3d& body_from_marker);

// A set of markers with unique ids and O(1) lookup by id. Markers keep the order in
// which they were added (the order of the CSV rows).
class MarkerMap {
 public:
  MarkerMap() = default;
  // Throws Error(kBadInput) listing the duplicated ids, if any.
  explicit MarkerMap(std::vector<Marker> markers);

  // Adds a marker. Returns false, leaving the map unchanged, when its id is taken.
  bool Add(Marker marker);

  const std::vector<Marker>& markers() const { return markers_; }
  std::size_t size() const { return markers_.size(); }
  bool empty() const { return markers_.empty(); }
  std::vector<Marker>::const_iterator begin() const { return markers_.begin(); }
  std::vector<Marker>::const_iterator end() const { return markers_.end(); }

  // The marker with this id, or nullptr.
  const Marker* Find(int id) const;
  bool Contains(int id) const { return Find(id) != nullptr; }

  // Distinct non-empty part names in order of first appearance; empty for a single body.
  std::vector<std::string> Parts() const;
  // The markers of one part ("" selects the markers without a part).
  MarkerMap Part(const std::string& part) const;
  // The marker ids, in map order.
  std::vector<int> Ids() const;

 private:
  std::vector<Marker> markers_;
  std::unordered_map<int, std::size_t> index_;  // id -> position in markers_
};

// Ids that occur more than once in `markers`, ascending, each listed once.
std::vector<int> DuplicateMarkerIds(const std::vector<Marker>& markers);

}  // namespace hoikit
