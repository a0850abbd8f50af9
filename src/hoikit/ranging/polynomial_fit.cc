#include "hoikit/ranging/polynomial_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

void CheckSamples(const std::vector<double>& x, const std::vector<double>& y,
                  int degree) {
  if (x.size() != y.size()) {
    ThrowBadInput("polynomial fit: " + std::to_string(x.size()) + " inputs but " +
                  std::to_string(y.size()) + " outputs");
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      ThrowBadInput("polynomial fit: sample " + std::to_string(i) + " is not finite");
    }
  }
  if (degree < 0) ThrowUsage("polynomial fit: degree must be >= 0");
  const std::set<double> distinct(x.begin(), x.end());
  if (static_cast<int>(distinct.size()) < degree + 1) {
    ThrowBadInput("polynomial fit: degree " + std::to_string(degree) + " needs " +
                      std::to_string(degree + 1) + " distinct inputs, got " +
                      std::to_string(distinct.size()),
                  {}, "record calibration frames at more distances");
  }
}

PolynomialModel Solve(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<std::size_t>& rows, int degree, double centre,
                      double half_range) {
  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd xv(m, degree + 1);  // X_v of Eq. 3
  Eigen::VectorXd yr(m);              // Y_r of Eq. 3
  for (int i = 0; i < m; ++i) {
    const double t = (x[rows[i]] - centre) / half_range;
    double p = 1.0;
    for (int j = 0; j <= degree; ++j, p *= t) xv(i, j) = p;
    yr(i) = y[rows[i]];
  }
  PolynomialModel model;
  model.degree = degree;
  model.centre = centre;
  model.half_range = half_range;
  const Eigen::VectorXd theta = xv.colPivHouseholderQr().solve(yr);  // minimises Eq. 4
  model.coefficients.assign(theta.data(), theta.data() + theta.size());
  model.rmse = std::sqrt((xv * theta - yr).squaredNorm() / std::max(1, m));
  return model;
}

}  // namespace

bool PolynomialModel::InDomain(double x) const {
  const double slack = domain_margin * (x_max - x_min);
  return std::isfinite(x) && x >= x_min - slack && x <= x_max + slack;
}

double PolynomialModel::Evaluate(double x) const {
  const double t = (x - centre) / half_range;
  double value = 0.0;
  for (int j = degree; j >= 0; --j) value = value * t + coefficients[j];  // Horner
  return value;
}

std::optional<double> PolynomialModel::Predict(double x) const {
  if (!InDomain(x)) return std::nullopt;
  return Evaluate(x);
}

PolynomialModel FitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                              int degree) {
  CheckSamples(x, y, degree);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double centre = 0.5 * (*lo + *hi);
  const double half_range = std::max(0.5 * (*hi - *lo), 1e-12);
  std::vector<std::size_t> rows(x.size());
  std::iota(rows.begin(), rows.end(), 0);
  PolynomialModel model = Solve(x, y, rows, degree, centre, half_range);
  model.x_min = *lo;
  model.x_max = *hi;
  return model;
}

void PolynomialCvOptions::Check() const {
  HOIKIT_CHECK_OPTION(PolynomialCvOptions, min_degree, min_degree >= 0);
  HOIKIT_CHECK_OPTION(PolynomialCvOptions, max_degree, max_degree >= min_degree);
  HOIKIT_CHECK_OPTION(PolynomialCvOptions, folds, folds >= 2);
  HOIKIT_CHECK_OPTION(PolynomialCvOptions, min_relative_gain, min_relative_gain >= 0);
  HOIKIT_CHECK_OPTION(PolynomialCvOptions, domain_margin, domain_margin >= 0);
}

PolynomialModel FitPolynomialCv(const std::vector<double>& x,
                                const std::vector<double>& y,
                                const PolynomialCvOptions& options) {
  options.Check();
  CheckSamples(x, y, options.min_degree);
  const std::size_t n = x.size();
  if (n < static_cast<std::size_t>(2 * options.folds)) {
    ThrowBadInput("polynomial fit: cross-validation with " +
                  std::to_string(options.folds) + " folds needs at least " +
                  std::to_string(2 * options.folds) + " samples, got " +
                  std::to_string(n));
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(options.seed);
  std::shuffle(order.begin(), order.end(), rng);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double centre = 0.5 * (*lo + *hi);
  const double half_range = std::max(0.5 * (*hi - *lo), 1e-12);

  std::vector<double> cv(options.max_degree + 1, INFINITY);
  const std::set<double> distinct(x.begin(), x.end());
  for (int degree = options.min_degree; degree <= options.max_degree; ++degree) {
    if (static_cast<int>(distinct.size()) < degree + 1) break;
    double sse = 0.0;
    for (int fold = 0; fold < options.folds; ++fold) {
      std::vector<std::size_t> train, test;
      for (std::size_t k = 0; k < n; ++k) {
        (static_cast<int>(k % options.folds) == fold ? test : train).push_back(order[k]);
      }
      const PolynomialModel m = Solve(x, y, train, degree, centre, half_range);
      for (std::size_t i : test) sse += std::pow(m.Evaluate(x[i]) - y[i], 2);
    }
    cv[degree] = std::sqrt(sse / static_cast<double>(n));
  }
  // The lowest degree whose held-out RMSE no higher degree beats by min_relative_gain.
  int best = options.min_degree;
  for (int degree = options.min_degree + 1; degree <= options.max_degree; ++degree) {
    if (cv[degree] < cv[best] * (1.0 - options.min_relative_gain)) best = degree;
  }
  PolynomialModel model = FitPolynomial(x, y, best);
  model.cv_rmse = cv[best];
  model.cv_rmse_by_degree = cv;
  model.domain_margin = options.domain_margin;
  return model;
}

}  // namespace hoikit
