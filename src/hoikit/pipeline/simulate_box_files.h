// The non-image files of a synthetic box session. Formats shared with other stages go
// through io/ (session.yaml, marker maps, intrinsics, rig, poses); the files only the
// simulator writes are defined here:
//
//   capture/forces.csv step,rotation_rad,thumb_n,index_n,middle_n,pinky_n
//                                       what the fingertip sensors read (newtons)
//   ground_truth/mass_properties.yaml   mass_kg, com_in_object (m), inertia_about_com
//                                       (kg m^2, object axes), the bar configuration
//   ground_truth/contact_forces.csv     step,finger,px,py,pz,nx,ny,nz,fx,fy,fz,normal_n:
//                                       contact point, inward normal and the full force
//                                       on the object, object frame (m, N)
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
