#include "hoikit/markers/marker_map.h"

#include <algorithm>
#include <cassert>
#include <map>
#include <string>
#include <utility>

#include "hoikit/core/error.h"

namespace hoikit {

double Marker::Side() const {
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += (corners_in_body[(i + 1) % 4] - corners_in_body[i]).norm();
  }
  return sum / 4.0;
}

Eigen::Vector3d Marker::Center() const {
  return (corners_in_body[0] + corners_in_body[1] + corners_in_body[2] +
          corners_in_body[3]) /
         4.0;
}

std::array<Eigen::Vector3d, 4> SquareMarkerCorners(double side_m,
                                                   const Rigid3d& body_from_marker) {
  const double h = side_m / 2.0;
  return {body_from_marker * Eigen::Vector3d(-h, h, 0.0),
          body_from_marker * Eigen::Vector3d(h, h, 0.0),
          body_from_marker * Eigen::Vector3d(h, -h, 0.0),
          body_from_marker * Eigen::Vector3d(-h, -h, 0.0)};
}

MarkerMap::MarkerMap(std::vector<Marker> markers) {
  const std::vector<int> duplicates = DuplicateMarkerIds(markers);
  if (!duplicates.empty()) {
    std::string ids;
    for (int id : duplicates) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    ThrowBadInput("duplicate marker ids: " + ids, {},
                  "every marker of a map needs its own id");
  }
  markers_ = std::move(markers);
  index_.reserve(markers_.size());
  for (std::size_t i = 0; i < markers_.size(); ++i) index_.emplace(markers_[i].id, i);
}

bool MarkerMap::Add(Marker marker) {
  const auto [it, inserted] = index_.emplace(marker.id, markers_.size());
  if (!inserted) return false;
  markers_.push_back(std::move(marker));
  return true;
}

const Marker* MarkerMap::Find(int id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? nullptr : &markers_[it->second];
}

std::vector<std::string> MarkerMap::Parts() const {
  std::vector<std::string> parts;
  for (const Marker& m : markers_) {
    if (m.part.empty()) continue;
    if (std::find(parts.begin(), parts.end(), m.part) == parts.end()) {
      parts.push_back(m.part);
    }
  }
  return parts;
}

MarkerMap MarkerMap::Part(const std::string& part) const {
  MarkerMap sub;
  for (const Marker& m : markers_) {
    if (m.part == part) sub.Add(m);
  }
  return sub;
}

std::vector<int> MarkerMap::Ids() const {
  std::vector<int> ids;
  ids.reserve(markers_.size());
  for (const Marker& m : markers_) ids.push_back(m.id);
  return ids;
}

std::vector<int> DuplicateMarkerIds(const std::vector<Marker>& markers) {
  std::map<int, int> count;
  for (const Marker& m : markers) ++count[m.id];
  std::vector<int> duplicates;
  for (const auto& [id, n] : count) {
    if (n > 1) duplicates.push_back(id);
  }
  return duplicates;
}

}  // namespace hoikit
