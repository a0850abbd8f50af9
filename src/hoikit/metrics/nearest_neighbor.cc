#include "hoikit/metrics/nearest_neighbor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Spreads the low 4 bits of v to every third bit.
std::uint32_t SpreadBits(std::uint32_t v) {
  std::uint32_t out = 0;
  for (int b = 0; b < 4; ++b) out |= ((v >> b) & 1u) << (3 * b);
  return out;
}

// The columns of `points` in Morton (z-curve) order of the cells of a 16^3 grid over
// their bounding box (a counting sort: linear time): consecutive points are close, so
// each query's nearest point is a tight bound for the next one's search.
std::vector<int> MortonOrder(const Eigen::Matrix3Xd& points) {
  constexpr int kCells = 16 * 16 * 16;
  if (points.cols() == 0) return {};
  const Eigen::Vector3d lo = points.rowwise().minCoeff();
  const double extent = (points.rowwise().maxCoeff() - lo).maxCoeff();
  const double scale = extent > 0.0 ? 15.999 / extent : 0.0;
  std::vector<std::uint16_t> keys(points.cols());
  std::vector<int> start(kCells + 1, 0);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    std::uint32_t key = 0;
    for (int d = 0; d < 3; ++d) {
      const double cell = (points(d, i) - lo[d]) * scale;
      if (cell >= 0.0 && cell < 16.0) key |= SpreadBits(static_cast<std::uint32_t>(cell)) << d;
    }
    keys[i] = static_cast<std::uint16_t>(key);
    ++start[key + 1];
  }
  for (int c = 0; c < kCells; ++c) start[c + 1] += start[c];
  std::vector<int> order(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) order[start[keys[i]]++] = static_cast<int>(i);
  return order;
}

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
  if (!impl_->tree) return out.setConstant(kInf);
  const Eigen::Matrix3Xd& points = impl_->cloud.points;
  int previous = -1;
  for (const int i : MortonOrder(queries)) {
    const Eigen::Vector3d q = queries.col(i);
    // The previous query's nearest point bounds this one's nearest distance; widened by
    // a few ulps so that the point itself is found when it is the nearest.
    const double bound = previous < 0 ? std::numeric_limits<double>::max()
                                      : (q - points.col(previous)).squaredNorm() *
                                            (1.0 + 1e-12);
    BoundedNearest result(bound);
    impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
    if (result.found()) previous = static_cast<int>(result.index());
    out[i] = result.found() ? std::sqrt(result.best()) : std::sqrt(bound);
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
