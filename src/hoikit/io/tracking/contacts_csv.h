// Fingertip contact points, results/contacts.csv (written by `hoikit track`): one row
// per step and finger, the sensor's contact point on the object and the contact
// normal into the object, object frame (metres, unit vector), and how many cameras
// saw the fingertip at that step (1 = single-view pose):
//
//   step,finger,px,py,pz,nx,ny,nz,num_cameras
//   0,thumb,0.0003,-0.0011,-0.025,0,0,1,3
//
// A (step, finger) without a fingertip pose has no row (never NaN).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ContactRow {
  int step = 0;
  std::string finger;
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::Zero();
  int num_cameras = 0;
};

// Atomic. A non-finite value, a negative step, a bad finger name or a repeated
// (step, finger) is Error(kInternal).
void WriteContactsCsv(const std::filesystem::path& path,
                      const std::vector<ContactRow>& rows);
// Errors name the file, line and column.
std::vector<ContactRow> ReadContactsCsv(const std::filesystem::path& path);

}  // namespace hoikit
