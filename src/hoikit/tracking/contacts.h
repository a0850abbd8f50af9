// Fingertip contact points on the object (seed 004 §4.3): each fingertip carries a
// force sensor under a silicone pad on the face that touches the object. With the
// finger frame of the session's fingertip map (origin at the cube-like fingertip's
// centre, z along the sensor's normal towards the object), the contact point is
//   contact_in_finger = (half_side + pad) · z,
// half_side measured from the map itself (the markers sit on the cube's faces), and
// per step contact_in_object = object_from_finger · contact_in_finger.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/marker_map.h"

namespace hoikit {

struct ContactOptions {
  // Silicone pad thickness over the sensor, metres (seed 004 §4.3: 2 mm).
  double pad_m = 0.002;
  // The sensor's normal in the finger frame (unit after normalisation).
  Eigen::Vector3d normal_in_finger = Eigen::Vector3d::UnitZ();

  void Check() const;
};

// Half the fingertip's side: the mean distance of its markers' centres from the
// finger-frame origin, metres. 0 for an empty map.
double FingertipHalfSide(const MarkerMap& part_markers);

// The sensor's contact point in the finger frame.
Eigen::Vector3d ContactInFinger(const MarkerMap& part_markers,
                                const ContactOptions& options);

struct ContactPoint {
  int step = 0;
  std::string finger;
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();   // metres
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::Zero();  // unit, into the object
};

ContactPoint MakeContact(int step, const std::string& finger,
                         const Rigid3d& object_from_finger,
                         const Eigen::Vector3d& contact_in_finger,
                         const ContactOptions& options);

}  // namespace hoikit
