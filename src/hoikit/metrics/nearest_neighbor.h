// Nearest-neighbour distances between point sets through a nanoflann KD-tree. Every
// metric that needs "the closest point of set B to each point of set A" (F-score,
// ADD-S, interaction fields, contact) goes through this one index, and its tests
// compare it against brute force.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace hoikit {

// A KD-tree over a fixed 3D point set (copied in). Queries are thread-safe.
class PointIndex {
 public:
  explicit PointIndex(const Eigen::Matrix3Xd& points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  int size() const;

  // Euclidean distance from `query` to its nearest indexed point, and that point's
  // index (-1 and +inf when the set is empty).
  double NearestDistance(const Eigen::Vector3d& query, int* index = nullptr) const;

  // The nearest distance if it is strictly below `bound`, otherwise +inf. Faster than
  // NearestDistance when only "closer than bound" matters (F-score, contact): the
  // search never descends into cells farther than `bound`.
  double NearestDistanceBelow(const Eigen::Vector3d& query, double bound) const;

  // True when some indexed point is strictly closer than `radius`; stops at the first
  // one found.
  bool AnyWithin(const Eigen::Vector3d& query, double radius) const;

  // The `k` nearest indexed points to indexed point `i` other than itself (fewer when
  // the set is smaller), nearest first.
  std::vector<int> NeighborsOf(int i, int k) const;

  // NearestDistance for every column of `queries` (the same values). The queries are
  // visited in Morton order, each search bounded by the distance to the previous
  // query's nearest point: 778 x 2,000 vertices (bench/fields_bench.cc) in ~0.3 ms
  // instead of ~0.5 ms.
  Eigen::VectorXd NearestDistances(const Eigen::Matrix3Xd& queries) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Brute-force reference: distance from each column of `queries` to the nearest column
// of `points` (+inf when `points` is empty). O(n m); for tests and tiny sets.
Eigen::VectorXd BruteForceNearestDistances(const Eigen::Matrix3Xd& queries,
                                           const Eigen::Matrix3Xd& points);

}  // namespace hoikit
