#include "hoikit/tracking/contacts.h"

#include <cmath>

#include "hoikit/core/check.h"

namespace hoikit {

void ContactOptions::Check() const {
  HOIKIT_CHECK_OPTION(ContactOptions, pad_m, pad_m >= 0.0 && std::isfinite(pad_m));
  const double normal_norm = normal_in_finger.norm();
  HOIKIT_CHECK_OPTION(ContactOptions, normal_norm,
                      std::isfinite(normal_norm) && normal_norm > 1e-9);
}

double FingertipHalfSide(const MarkerMap& part_markers) {
  if (part_markers.empty()) return 0.0;
  double sum = 0.0;
  for (const Marker& m : part_markers) sum += m.Center().norm();
  return sum / static_cast<double>(part_markers.size());
}

Eigen::Vector3d ContactInFinger(const MarkerMap& part_markers,
                                const ContactOptions& options) {
  options.Check();
  return options.normal_in_finger.normalized() *
         (FingertipHalfSide(part_markers) + options.pad_m);
}

ContactPoint MakeContact(int step, const std::string& finger,
                         const Rigid3d& object_from_finger,
                         const Eigen::Vector3d& contact_in_finger,
                         const ContactOptions& options) {
  ContactPoint c;
  c.step = step;
  c.finger = finger;
  c.point_in_object = object_from_finger * contact_in_finger;
  c.normal_in_object =
      object_from_finger.rotation * options.normal_in_finger.normalized();
  return c;
}

}  // namespace hoikit
