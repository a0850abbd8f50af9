#include "hoikit/metrics/nearest_neighbor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

namespace hoikit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// nanoflann's dataset interface over a 3xN matrix.
struct Cloud {
  Eigen::Matrix3Xd points;
  std::size_t kdtree_get_point_count() const { return points.cols(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points(dim, i); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                        Cloud, 3, unsigned>;

// A result set that keeps only the single nearest point whose squared distance is
// below an initial bound; the bound prunes the search.
class BoundedNearest {
 public:
  using DistanceType = double;
  explicit BoundedNearest(double bound_squared) : best_(bound_squared) {}
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(double dist, unsigned index) {
    if (dist < best_) {
      best_ = dist;
      index_ = index;
      found_ = true;
    }
    return true;
  }
  double worstDist() const { return best_; }
  bool found() const { return found_; }
  double best() const { return best_; }
  unsigned index() const { return index_; }

 private:
  double best_;
  unsigned index_ = 0;
  bool found_ = false;
};

// Stops the search at the first point whose distance is strictly below the radius.
class AnyBelow {
 public:
  using DistanceType = double;
  explicit AnyBelow(double radius)
      : radius_(radius), bound_(radius * radius * (1.0 + 1e-12)) {}
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(double dist, unsigned) {
    if (std::sqrt(dist) < radius_) {
      found_ = true;
      return false;
    }
    return true;
  }
  double worstDist() const { return bound_; }
  bool found() const { return found_; }

 private:
  double radius_, bound_;
  bool found_ = false;
};

}  // namespace

struct PointIndex::Impl {
  Cloud cloud;
  std::unique_ptr<Tree> tree;
};

PointIndex::PointIndex(const Eigen::Matrix3Xd& points) : impl_(std::make_unique<Impl>()) {
  impl_->cloud.points = points;
  if (points.cols() > 0) {
    impl_->tree = std::make_unique<Tree>(3, impl_->cloud,
                                         nanoflann::KDTreeSingleIndexAdaptorParams(16));
    impl_->tree->buildIndex();
  }
}

PointIndex::~PointIndex() = default;

int PointIndex::size() const { return static_cast<int>(impl_->cloud.points.cols()); }

double PointIndex::NearestDistance(const Eigen::Vector3d& query, int* index) const {
  if (!impl_->tree) {
    if (index) *index = -1;
    return kInf;
  }
  BoundedNearest result(std::numeric_limits<double>::max());
  impl_->tree->findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (index) *index = result.found() ? static_cast<int>(result.index()) : -1;
  return result.found() ? std::sqrt(result.best()) : kInf;
}

double PointIndex::NearestDistanceBelow(const Eigen::Vector3d& query,
                                        double bound) const {
  if (!impl_->tree || !(bound > 0.0)) return kInf;
  // Widen the squared bound by a few ulps so that the final comparison is made on the
  // square-rooted distance, exactly as the reference scripts do.
  BoundedNearest result(bound * bound * (1.0 + 1e-12));
  impl_->tree->findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (!result.found()) return kInf;
  const double d = std::sqrt(result.best());
  return d < bound ? d : kInf;
}

bool PointIndex::AnyWithin(const Eigen::Vector3d& query, double radius) const {
  if (!impl_->tree || !(radius > 0.0)) return false;
  AnyBelow result(radius);
  impl_->tree->findNeighbors(result, query.data(), nanoflann::SearchParams());
  return result.found();
}

std::vector<int> PointIndex::NeighborsOf(int i, int k) const {
  const int n = size();
  const int count = std::min(k + 1, n);
  std::vector<unsigned> indices(count);
  std::vector<double> dists(count);
  if (count == 0) return {};
  nanoflann::KNNResultSet<double, unsigned> result(count);
  result.init(indices.data(), dists.data());
  impl_->tree->findNeighbors(result, impl_->cloud.points.col(i).data(),
                             nanoflann::SearchParams());
  std::vector<int> out;
  for (std::size_t j = 0; j < result.size(); ++j) {
    if (static_cast<int>(indices[j]) != i && static_cast<int>(out.size()) < k) {
      out.push_back(static_cast<int>(indices[j]));
    }
  }
  return out;
}

Eigen::VectorXd PointIndex::NearestDistances(const Eigen::Matrix3Xd& queries) const {
  Eigen::VectorXd out(queries.cols());
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    out[i] = NearestDistance(queries.col(i));
  }
  return out;
}

Eigen::VectorXd BruteForceNearestDistances(const Eigen::Matrix3Xd& queries,
                                           const Eigen::Matrix3Xd& points) {
  Eigen::VectorXd out(queries.cols());
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    double best = kInf;
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      best = std::min(best, (queries.col(i) - points.col(j)).squaredNorm());
    }
    out[i] = std::sqrt(best);
  }
  return out;
}

}  // namespace hoikit
