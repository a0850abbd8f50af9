// The object classes a handover knows, each with its 3D box size: what turns the 9
// box keypoints' pose (keypoint_pose.h) into metres. Extents along the object frame's
// axes in Objectron's convention (+y up, +z towards the object's front), metres. The
// file format is io/handover/object_classes_csv.h.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

namespace hoikit {

using ObjectClasses = std::map<std::string, Eigen::Vector3d>;  // name → (x, y, z) m

// hoikit's table of typical household objects (Objectron's cup, camera and shoe among
// them); measure your own objects and edit the session's objects.csv.
ObjectClasses DefaultObjectClasses();

// "bottle, box, cup" (for error messages).
std::string ObjectClassList(const ObjectClasses& classes);

}  // namespace hoikit
