// The object classes of a handover session and their 3D box sizes
// (object_pose/object_classes.h) as CSV
// (io/base/csv.h dialect), one class per row, extents along the object frame's axes
// in Objectron's convention (+y up, +z towards the object's front), metres:
//
//   class,size_x_m,size_y_m,size_z_m
//   # hoikit object classes: box extents in the object frame (+y up), metres
//   cup,0.085,0.095,0.085
//   bottle,0.07,0.22,0.07
//
// Class names are the detector's labels, compared exactly (lower case by
// convention). `hoikit simulate handover` writes DefaultObjectClasses()
// (object_pose/object_classes.h) as the session's objects.csv.
#pragma once

#include <filesystem>

#include "hoikit/object_pose/object_classes.h"

namespace hoikit {

// Throws hoikit::Error: kIo for a missing file; kBadInput naming the line and column
// for a missing column, an empty or repeated class, a size that is not a positive
// finite number.
ObjectClasses ReadObjectClassesCsv(const std::filesystem::path& path);

// Writes atomically, with the comment line above.
void WriteObjectClassesCsv(const std::filesystem::path& path, const ObjectClasses& classes);

}  // namespace hoikit
