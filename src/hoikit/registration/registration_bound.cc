#include "hoikit/registration/registration_bound.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "hoikit/core/error.h"

namespace hoikit {

RegistrationBound ComputeRegistrationBound(const MeshSurface& surface,
                                           const Eigen::Matrix3Xd& markers_in_object,
                                           double noise) {
  if (!(noise > 0.0)) ThrowUsage("noise must be > 0 metres");
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < markers_in_object.cols(); ++k) {
    const Eigen::Vector3d x = markers_in_object.col(k);
    const Eigen::Vector3d n = surface.Closest(x).direction;
    Eigen::Matrix<double, 6, 1> row;
    row << x.cross(n), n;
    information += row * row.transpose() / (noise * noise);
  }
  RegistrationBound out;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(information);
  if (!(eigen.eigenvalues()(0) > 1e-9 * eigen.eigenvalues()(5))) return out;
  out.determined = true;
  out.covariance = information.inverse();
  out.rotation_rms = std::sqrt(out.covariance.topLeftCorner<3, 3>().trace());
  out.translation_rms = std::sqrt(out.covariance.bottomRightCorner<3, 3>().trace());
  return out;
}

}  // namespace hoikit
