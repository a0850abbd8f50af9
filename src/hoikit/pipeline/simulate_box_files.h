// The non-image files of a synthetic box session (io/session/session.h names every
// path), each written through io/:
//
//   session.yaml                        io/session/session.h
//   markers/{box,object,fingertips}.csv io/calibration/marker_map_csv.h
//   capture/forces.csv                  what the fingertip sensors read, one row per
//                                       step (io/physics/forces_csv.h)
//   ground_truth/intrinsics/<camera>.yaml, rig.yaml     io/calibration/
//   ground_truth/object_poses.yaml, fingertip_poses.yaml  io/tracking/pose_yaml.h
//   ground_truth/mass_properties.yaml   mass properties and the object's build
//                                       (io/physics/mass_properties_truth_yaml.h)
//   ground_truth/contact_forces.csv     contact point, inward normal and the full force
//                                       on the object (io/physics/contact_forces_csv.h)
//   ground_truth/calib/<camera>/board_poses.yaml   cam_from_board per view
#pragma once

#include <string>
#include <vector>

#include "hoikit/io/session/session.h"
#include "hoikit/sim/box_world.h"
#include "hoikit/sim/calib_views.h"

namespace hoikit {

// session.yaml, markers/*.csv, capture/forces.csv and ground_truth/ (all but the
// per-image corner files and board poses).
void WriteSessionFiles(const SessionLayout& layout, const BoxWorld& world,
                       const CalibViewsOptions& calib, const std::string& source);

// ground_truth/calib/<camera>/board_poses.yaml.
void WriteBoardPoses(const SessionLayout& layout, const std::string& camera,
                     const std::vector<Rigid3d>& cam_from_board);

}  // namespace hoikit
