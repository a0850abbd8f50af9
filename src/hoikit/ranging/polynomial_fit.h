// The shallow ranging network of seed 000 §3.1: a univariate polynomial
// f(x) = θ0 + θ1 x + … + θn x^n (Eq. 1) mapping an image-plane keypoint distance x
// (pixels) to the physical hand-to-lens distance y (metres), fitted by least squares on
// the Vandermonde matrix (Eq. 2-6).
//
// Two departures from the printed equations, both invisible in the result:
//   * x is mapped to t = (x - centre) / half_range in [-1, 1] before the Vandermonde
//     matrix is built, and θ is found by Householder QR rather than by inverting
//     X_vᵀX_v (Eq. 6). Both give the same least-squares minimiser of Eq. 4 (the
//     polynomials in x and in t span the same space), but the normal equations of a
//     degree-6 Vandermonde matrix in raw pixels have a condition number near 1e30.
//   * The paper does not say how n is chosen. FitPolynomialCv picks it by k-fold
//     cross-validation (the degree with the smallest held-out RMSE).
// A polynomial fitted on [x_min, x_max] is meaningless outside it, so Predict refuses
// to extrapolate beyond a small margin instead of returning a silent wrong distance.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace hoikit {

struct PolynomialModel {
  int degree = 0;
  std::vector<double> coefficients;  // θ in the scaled variable t, θ0 first
  double centre = 0.0;               // t = (x - centre) / half_range
  double half_range = 1.0;
  double x_min = 0.0;  // calibrated domain of x (pixels)
  double x_max = 0.0;
  double domain_margin = 0.05;            // relative to (x_max - x_min): allowed slack
  double rmse = 0.0;                      // training residual RMSE (metres)
  double cv_rmse = 0.0;                   // held-out RMSE of the chosen degree (metres)
  std::vector<double> cv_rmse_by_degree;  // index = degree (0 unused)

  bool InDomain(double x) const;
  // f(x) inside the calibrated domain, nullopt outside it (seed 000 §3.1 refuses to
  // interpolate beyond its samples; we make the refusal explicit).
  std::optional<double> Predict(double x) const;
  // f(x) anywhere: for callers that have decided extrapolation is acceptable.
  double Evaluate(double x) const;
};

// Least squares fit of one degree (Eq. 1-6). Throws Error(kBadInput) on mismatched
// sizes, non-finite samples, or fewer distinct x than degree + 1.
PolynomialModel FitPolynomial(const std::vector<double>& x, const std::vector<double>& y,
                              int degree);

struct PolynomialCvOptions {
  int min_degree = 1;
  int max_degree = 6;  // higher degrees oscillate between samples (Runge)
  int folds = 5;
  std::uint64_t seed = 0;  // fold assignment (deterministic shuffle)
  // A degree is preferred over a higher one unless the higher one lowers the held-out
  // RMSE by more than this relative amount (parsimony against noise-fitting).
  double min_relative_gain = 0.01;
  double domain_margin = 0.05;
  void Check() const;
};

// Chooses the degree by k-fold cross-validation and refits on all samples.
PolynomialModel FitPolynomialCv(const std::vector<double>& x,
                                const std::vector<double>& y,
                                const PolynomialCvOptions& options = {});

}  // namespace hoikit
