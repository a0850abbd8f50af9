// The object-register stage (`hoikit object register`): the pose of an object mesh in
// the frame of the rigid body its markers form (seed 003 C.1, Eq. 1-2), from the
// markers' positions in that frame and the mesh.
//
// Reads the markers (id,x,y,z in metres, the body frame: the format of
// io/calibration/surveyed_points_csv.h), the mesh (PLY, io/benchmarks/ply_reader.h,
// coordinates times mesh_scale) and, when given, an initial object_from_body (pose
// YAML, io/tracking/pose_yaml.h, step 0). Without an initial pose the search of
// registration/global_registration.h runs and its ambiguity is reported; with one,
// RegisterObject refines it. Writes the pose (transform object_from_body, step 0, the
// 1 sigma in its quality) when `out` is set.
#pragma once

#include <filesystem>
#include <vector>

#include "hoikit/registration/global_registration.h"

namespace hoikit {

struct ObjectRegisterOptions {
  std::filesystem::path markers;  // markers.csv
  std::filesystem::path mesh;     // object.ply
  std::filesystem::path init;     // optional pose YAML (object_from_body)
  std::filesystem::path out;      // optional pose YAML written
  double mesh_scale = 1.0;        // PLY coordinates to metres (1e-3 for millimetres)
  GlobalRegistrationOptions registration;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct ObjectRegisterSummary {
  std::vector<int> marker_ids;      // file order, as registration.best.markers
  int mesh_faces = 0;
  bool closed = false;
  bool from_init = false;           // an initial pose was given
  GlobalRegistration registration;  // from_init: best only, starts = 1
  std::filesystem::path output;     // empty when not written
  double seconds = 0.0;
};

// Errors (bad input) name the file: an open mesh, markers far from the surface, fewer
// markers than needed, a pose file whose transform is not object_from_body.
ObjectRegisterSummary RegisterObjectFromFiles(const ObjectRegisterOptions& options);

}  // namespace hoikit
