// RegisterObjectAdam: the seed's solver (C.1: Adam, learning rate 1e-4) on Eq. 2.
#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/registration/object_registration.h"

namespace hoikit {

ObjectRegistration RegisterObjectAdam(const MeshSurface& surface,
                                      const Eigen::Matrix3Xd& markers_in_body,
                                      const Rigid3d& object_from_body_init,
                                      const ObjectRegistrationOptions& options) {
  CheckRegistrationInputs(surface, markers_in_body, object_from_body_init, options);
  constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;  // PyTorch defaults
  Eigen::Matrix3d rotation = object_from_body_init.RotationMatrix();
  Eigen::Vector3d translation = object_from_body_init.translation;
  Eigen::Matrix<double, 6, 1> m = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
  double beta1_power = 1.0, beta2_power = 1.0;
  for (int step = 0; step < options.adam_steps; ++step) {
    // Gradient of the gated sum of losses with respect to a left perturbation
    // (rotation about the object origin, translation), object frame.
    Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < markers_in_body.cols(); ++k) {
      const Eigen::Vector3d x = rotation * markers_in_body.col(k) + translation;
      const SurfacePoint nearest = surface.Closest(x);
      const double s = nearest.signed_distance - options.marker_radius;
      if (!(std::abs(s) < options.alpha)) continue;
      const double dloss = s >= 0.0 ? 1.0 : -2.0;
      gradient.head<3>() += dloss * x.cross(nearest.direction);
      gradient.tail<3>() += dloss * nearest.direction;
    }
    m = kBeta1 * m + (1.0 - kBeta1) * gradient;
    v = kBeta2 * v + (1.0 - kBeta2) * gradient.cwiseAbs2();
    beta1_power *= kBeta1;
    beta2_power *= kBeta2;
    const Eigen::Matrix<double, 6, 1> m_hat = m / (1.0 - beta1_power);
    const Eigen::Matrix<double, 6, 1> v_hat = v / (1.0 - beta2_power);
    const Eigen::Matrix<double, 6, 1> delta =
        -options.adam_learning_rate *
        m_hat.cwiseQuotient((v_hat.cwiseSqrt().array() + kEpsilon).matrix());
    const Eigen::Vector3d omega = delta.head<3>();
    const Eigen::Matrix3d turn =
        omega.norm() > 0.0
            ? Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix()
            : Eigen::Matrix3d::Identity();
    rotation = turn * rotation;
    translation = turn * translation + delta.tail<3>();
  }
  ObjectRegistration result;
  result.object_from_body = Rigid3d(rotation, translation);
  result.markers = FitMarkers(surface, markers_in_body, result.object_from_body,
                              options.alpha, options.marker_radius);
  result.objective = RegistrationObjective(result.markers);
  result.used_markers = CountUsed(result.markers);
  result.rounds = 1;
  result.iterations = options.adam_steps;
  AssessRegistration(surface, options, &result);
  return result;
}

}  // namespace hoikit
