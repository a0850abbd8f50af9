#include "hoikit/ranging/one_euro.h"

#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

double Alpha(double cutoff, double dt) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff);
  return 1.0 / (1.0 + tau / dt);
}

}  // namespace

void OneEuroOptions::Check() const {
  HOIKIT_CHECK_OPTION(OneEuroOptions, min_cutoff, min_cutoff > 0);
  HOIKIT_CHECK_OPTION(OneEuroOptions, beta, beta >= 0);
  HOIKIT_CHECK_OPTION(OneEuroOptions, derivative_cutoff, derivative_cutoff > 0);
}

OneEuroFilter::OneEuroFilter(const OneEuroOptions& options) : options_(options) {
  options_.Check();
}

void OneEuroFilter::Reset() {
  x_.reset();
  dx_ = 0.0;
  lag_ = 0.0;
}

double OneEuroFilter::Filter(double value, double t) {
  if (!x_ || !(t > t_)) {
    x_ = value;
    dx_ = 0.0;
    t_ = t;
    lag_ = 0.0;
    return value;
  }
  const double dt = t - t_;
  t_ = t;
  const double raw_dx = (value - *x_) / dt;
  const double ad = Alpha(options_.derivative_cutoff, dt);
  dx_ = ad * raw_dx + (1.0 - ad) * dx_;
  const double cutoff = options_.min_cutoff + options_.beta * std::abs(dx_);
  const double a = Alpha(cutoff, dt);
  x_ = a * value + (1.0 - a) * *x_;
  lag_ = 1.0 / (2.0 * std::numbers::pi * cutoff);
  return *x_;
}

}  // namespace hoikit
