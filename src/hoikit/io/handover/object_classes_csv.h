// The object classes a handover session knows, with each class's 3D box size: what
// turns the 9 box keypoints' pose (object_pose/keypoint_pose.h) into metres. CSV
// (io/base/csv.h dialect), one class per row, extents along the object frame's axes
// in Objectron's convention (+y up, +z towards the object's front), metres:
//
//   class,size_x_m,size_y_m,size_z_m
//   # hoikit object classes: box extents in the object frame (+y up), metres
//   cup,0.085,0.095,0.085
//   bottle,0.07,0.22,0.07
//
// Class names are the detector's labels, compared exactly (lower case by
// convention). DefaultObjectClasses() is hoikit's table of typical household
// objects (Objectron's cup, camera and shoe among them), written by `hoikit simulate
// handover` as the session's objects.csv; measure your own objects and edit it.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

namespace hoikit {

using ObjectClasses = std::map<std::string, Eigen::Vector3d>;  // name → (x, y, z) m

ObjectClasses DefaultObjectClasses();

// Throws hoikit::Error: kIo for a missing file; kBadInput naming the line and column
// for a missing column, an empty or repeated class, a size that is not a positive
// finite number.
ObjectClasses ReadObjectClassesCsv(const std::filesystem::path& path);

// Writes atomically, with the comment line above.
void WriteObjectClassesCsv(const std::filesystem::path& path, const ObjectClasses& classes);

// "bottle, box, cup" (for error messages).
std::string ObjectClassList(const ObjectClasses& classes);

}  // namespace hoikit
