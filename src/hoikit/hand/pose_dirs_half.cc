#include "hoikit/hand/pose_dirs_half.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

double RoundToHalf(double x) {
  const double a = std::fabs(x);
  if (a == 0.0 || !std::isfinite(a)) return x;
  // The spacing of halves at |x|: 2^(e - 10) for normal halves, 2^-24 below 2^-14.
  const int e = std::max(std::ilogb(a), -14);
  const double ulp = std::ldexp(1.0, e - 10);
  return std::nearbyint(x / ulp) * ulp;  // the default rounding: to nearest, ties even
}

RowMatrixXf RoundPoseDirsToHalf(const RowMatrixXd& exact) {
  RowMatrixXf out(exact.rows(), exact.cols());
  for (Eigen::Index first = 0; first < exact.rows(); first += kHandMeshBlockRows) {
    const Eigen::Index rows = std::min<Eigen::Index>(kHandMeshBlockRows, exact.rows() - first);
    for (Eigen::Index p = 0; p < exact.cols(); ++p) {
      const auto group = exact.block(first, p, rows, 1);
      const double largest = group.cwiseAbs().maxCoeff();
      const double scale = largest > 0.0 ? std::ldexp(1.0, std::ilogb(largest) - 14) : 1.0;
      for (Eigen::Index r = 0; r < rows; ++r) {
        out(first + r, p) = static_cast<float>(scale * RoundToHalf(group(r, 0) / scale));
      }
    }
  }
  return out;
}

double PoseDirsRoundingBound(const RowMatrixXd& exact, const RowMatrixXf& stored) {
  const Eigen::VectorXd per_coordinate =
      2.0 * (stored.cast<double>() - exact).cwiseAbs().rowwise().sum();
  double bound = 0.0;
  for (Eigen::Index v = 0; 3 * v < per_coordinate.size(); ++v) {
    bound = std::max(bound, per_coordinate.segment<3>(3 * v).norm());
  }
  return bound;
}

bool EncodeHalf(double y, std::uint16_t* bits) {
  if (!std::isfinite(y) || std::fabs(y) > 65504.0 || RoundToHalf(y) != y) return false;
  const std::uint16_t sign = std::signbit(y) ? 0x8000 : 0;
  const double a = std::fabs(y);
  if (a < std::ldexp(1.0, -14)) {  // subnormal (or zero): a = m 2^-24
    *bits = sign | static_cast<std::uint16_t>(std::ldexp(a, 24));
    return true;
  }
  const int e = std::ilogb(a);
  const auto mantissa = static_cast<std::uint16_t>(std::ldexp(a, 10 - e) - 1024.0);
  *bits = sign | static_cast<std::uint16_t>((e + 15) << 10) | mantissa;
  return true;
}

}  // namespace hoikit
