// The true contact forces of a synthetic session: ground_truth/contact_forces.csv
// (docs/formats.md), the answer that forces estimated from the fingertip sensors are
// measured against (seed 004 §2.1, §4.3):
//
//   step,finger,px,py,pz,nx,ny,nz,fx,fy,fz,normal_n
//   # True contact forces on the object (object frame): point p (m), inward normal n,
//   # force f (N, normal push plus friction). Static equilibrium: sum f = -m g and
//   # sum (p - com) x f = 0 (src/hoikit/sim/grasp_forces.h).
//   0,thumb,0.0003,-0.0011,-0.025,0,0,1,0.01,-0.02,4.1,4.1
//
// One row per step and finger: the contact point p and the unit normal n into the
// object (object frame, metres), the full contact force f on the object (newtons) and
// its normal component f . n (`normal_n`).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ContactForceRow {
  int step = 0;
  std::string finger;  // part name of markers/fingertips.csv
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d force_in_object = Eigen::Vector3d::Zero();
  double normal_n = 0.0;
};

// Atomic and exact. A non-finite value, a negative step, a bad finger name or a
// repeated (step, finger) is Error(kInternal).
void WriteContactForcesCsv(const std::filesystem::path& path,
                           const std::vector<ContactForceRow>& rows);
// In file order. Errors (kBadInput) name the file, line and column.
std::vector<ContactForceRow> ReadContactForcesCsv(const std::filesystem::path& path);

}  // namespace hoikit
