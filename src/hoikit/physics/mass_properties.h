// The inertial properties of a rigid body (seed 004 §2.1, Eq. 2.2-2.4): its mass m,
// its centre of mass c and its inertia tensor
//     I = ∫ rho(r) (|r|^2 I_3 - r r^T) dV,
// here always about the centre of mass (r measured from c) and along the axes of the
// frame the properties are expressed in. SI units: kg, metres, kg m^2.
//
// The operations every body is built with: the parallel-axis theorem (the tensor about
// another point), a frame change (`box_from_object` moves c and rotates the tensor into
// the box frame), the sum of parts (cavities subtract) and the principal axes.
// Arithmetic is spelled out element by element in a fixed order, so the same parts in
// the same order give the same bits on every platform.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct MassProperties {
  double mass_kg = 0.0;
  // Centre of mass in the frame the properties are expressed in (for an object, its
  // object frame), metres.
  Eigen::Vector3d com_in_object = Eigen::Vector3d::Zero();
  // About the centre of mass, axes of that frame, kg m^2. Symmetric.
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();
};

// The parallel-axis (Huygens-Steiner) term m (|d|^2 I_3 - d d^T) for a body of mass m
// whose centre of mass lies at d from the reference point.
Eigen::Matrix3d ParallelAxisTerm(double mass_kg, const Eigen::Vector3d& d);

// The inertia tensor about `point` (same frame and axes): I_c + m (|d|^2 I_3 - d d^T),
// d = c - point.
Eigen::Matrix3d InertiaAboutPoint(const MassProperties& body,
                                  const Eigen::Vector3d& point);

// The same body expressed in the target frame: c' = target_from_body * c and
// I' = R I R^T (R the rotation of target_from_body). E.g. the object's properties in
// the box frame at one rotation step: ExpressIn(box_from_object, in_object).
MassProperties ExpressIn(const Rigid3d& target_from_body, const MassProperties& body);

// A solid part of a composite body: its properties in the body's frame and whether it
// adds material (a part) or removes it (a cavity: the material that is not there,
// with the density of the body it is cut from).
struct SignedPart {
  MassProperties properties;
  bool cavity = false;
};

// The composite of the parts, in order: m = sum s_i m_i, c = sum s_i m_i c_i / m,
// I = sum s_i (I_i + m_i (|d_i|^2 I_3 - d_i d_i^T)), d_i = c_i - c, s_i = -1 for a
// cavity. Error(kBadInput) when the total mass is not positive or the tensor is not
// positive semi-definite (a cavity larger than the material around it).
MassProperties CombineParts(const std::vector<SignedPart>& parts);

// Principal moments (ascending, kg m^2) and axes: body_from_principal's columns are
// the unit axes, right-handed, so that I = A diag(moments) A^T.
struct PrincipalInertia {
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
PrincipalInertia PrincipalAxes(const Eigen::Matrix3d& inertia);

// Error(kBadInput) naming `what` unless the mass is positive and finite, c finite and
// the tensor symmetric (to 1e-9 of its norm) with principal moments >= 0 that satisfy
// the triangle inequality (each <= the sum of the other two, to 1e-9 of the largest),
// which every physical body's do.
void CheckPhysical(const MassProperties& body, const std::string& what);

}  // namespace hoikit
