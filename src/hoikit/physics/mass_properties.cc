#include "hoikit/physics/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

Eigen::Matrix3d ParallelAxisTerm(double mass_kg, const Eigen::Vector3d& d) {
  const double d2 = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
  Eigen::Matrix3d term;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      term(i, j) = mass_kg * ((i == j ? d2 : 0.0) - d[i] * d[j]);
  }
  return term;
}

Eigen::Matrix3d InertiaAboutPoint(const MassProperties& body,
                                  const Eigen::Vector3d& point) {
  return body.inertia_about_com +
         ParallelAxisTerm(body.mass_kg, body.com_in_object - point);
}

MassProperties ExpressIn(const Rigid3d& target_from_body, const MassProperties& body) {
  const Eigen::Matrix3d r = target_from_body.RotationMatrix();
  MassProperties out;
  out.mass_kg = body.mass_kg;
  out.com_in_object = target_from_body * body.com_in_object;
  const Eigen::Matrix3d rotated = r * body.inertia_about_com * r.transpose();
  out.inertia_about_com = 0.5 * (rotated + rotated.transpose());  // exactly symmetric
  return out;
}

MassProperties CombineParts(const std::vector<SignedPart>& parts) {
  MassProperties out;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const SignedPart& part : parts) {
    const double m = part.cavity ? -part.properties.mass_kg : part.properties.mass_kg;
    out.mass_kg += m;
    first_moment += m * part.properties.com_in_object;
  }
  if (!(out.mass_kg > 0) || !std::isfinite(out.mass_kg)) {
    ThrowBadInput("the parts add up to a mass of " + std::to_string(out.mass_kg) +
                  " kg; the cavities remove more material than there is");
  }
  out.com_in_object = first_moment / out.mass_kg;
  for (const SignedPart& part : parts) {
    const MassProperties& p = part.properties;
    const Eigen::Matrix3d about_com =
        p.inertia_about_com +
        ParallelAxisTerm(p.mass_kg, p.com_in_object - out.com_in_object);
    if (part.cavity) {
      out.inertia_about_com -= about_com;
    } else {
      out.inertia_about_com += about_com;
    }
  }
  CheckPhysical(out, "composite body");
  return out;
}

PrincipalInertia PrincipalAxes(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      0.5 * (inertia + inertia.transpose()));
  PrincipalInertia out;
  out.moments = solver.eigenvalues();  // ascending
  out.axes = solver.eigenvectors();
  // A fixed sign: the largest component of the first two axes positive, the third
  // their cross product (right-handed); + 0.0 turns -0 into 0 for printing.
  for (int k = 0; k < 2; ++k) {
    Eigen::Index largest = 0;
    out.axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (out.axes(largest, k) < 0) out.axes.col(k) = -out.axes.col(k);
  }
  out.axes.col(2) = out.axes.col(0).cross(out.axes.col(1));
  out.axes.array() += 0.0;
  return out;
}

void CheckPhysical(const MassProperties& body, const std::string& what) {
  if (!(body.mass_kg > 0) || !std::isfinite(body.mass_kg)) {
    ThrowBadInput(what + ": mass " + std::to_string(body.mass_kg) +
                  " kg is not positive");
  }
  if (!body.com_in_object.allFinite() || !body.inertia_about_com.allFinite()) {
    ThrowBadInput(what + ": centre of mass or inertia is not finite");
  }
  const Eigen::Matrix3d& i = body.inertia_about_com;
  const double scale = i.norm();
  if ((i - i.transpose()).norm() > 1e-9 * scale) {
    ThrowBadInput(what + ": inertia tensor is not symmetric");
  }
  const Eigen::Vector3d moments = PrincipalAxes(i).moments;
  const double tol = 1e-9 * std::max(scale, moments.cwiseAbs().maxCoeff());
  if (moments.minCoeff() < -tol) {
    ThrowBadInput(what + ": inertia tensor has a negative principal moment (" +
                  std::to_string(moments.minCoeff()) + " kg m^2)");
  }
  if (moments(2) > moments(0) + moments(1) + tol) {
    ThrowBadInput(what + ": principal moments break the triangle inequality (" +
                  std::to_string(moments(2)) + " > " + std::to_string(moments(0)) +
                  " + " + std::to_string(moments(1)) + " kg m^2)");
  }
}

}  // namespace hoikit
