// Readers for the hand benchmarks' prediction and ground-truth files:
// - FreiHAND / HO-3D pred.json: [xyz_list, verts_list], per frame 21 x [x, y, z] and
//   V x [x, y, z], metres. The same shape serves as ground truth; the datasets' own
//   evaluation_xyz.json / evaluation_verts.json are plain lists of frames.
// - HO-3D uses the OpenGL camera frame (y up, z backwards) and MANO's joint order with
//   the fingertips appended; Ho3dToHoikit converts both explicitly.
// - DexYCB's result text: one line per image, "image_id,x1,y1,z1,...,x21,y21,z21"
//   (64 comma-separated values), millimetres.
// - hoikit's JSON: {"frames": [{"frame": 0, "keypoints": [[x, y, z] x 21],
//   "vertices": [[x, y, z], ...]}, ...]}, metres, hoikit keypoint order.
// Python writes NaN / Infinity into JSON; they are read as NaN (a failed frame).
// pred.json and the point lists are streamed (io/base/json_stream.h: the file's text is
// never held whole); hoikit's JSON is parsed whole.
#pragma once

#include <string>
#include <vector>

#include "hoikit/metrics/hand_eval.h"

namespace hoikit {

// pred.json-shaped file: [keypoint lists, vertex lists] (both lists of frames).
std::vector<HandFrame> ReadPredJson(const std::string& path);

// A plain list of frames of points (evaluation_xyz.json or evaluation_verts.json).
std::vector<Eigen::Matrix3Xd> ReadPointListsJson(const std::string& path);

// Joins separate keypoint and vertex lists; throws when the frame counts differ. The
// overload taking rvalues moves the points instead of copying them (1.0 GB of
// FreiHAND frames are not held twice).
std::vector<HandFrame> JoinFrames(const std::vector<Eigen::Matrix3Xd>& keypoints,
                                  const std::vector<Eigen::Matrix3Xd>& vertices,
                                  const std::string& what);
std::vector<HandFrame> JoinFrames(std::vector<Eigen::Matrix3Xd>&& keypoints,
                                  std::vector<Eigen::Matrix3Xd>&& vertices,
                                  const std::string& what);

// HO-3D -> hoikit: x_cv = diag(1, -1, -1) x_gl for keypoints and vertices, and joint
// j of hoikit's order = HO-3D joint kHo3dJointForHoikit[j] (HO-3D's
// jointsMapManoToSimple).
inline constexpr int kHo3dJointForHoikit[21] = {0, 13, 14, 15, 16, 1,  2, 3, 17, 4, 5,
                                                6, 18, 10, 11, 12, 19, 7, 8, 9,  20};
void Ho3dToHoikit(std::vector<HandFrame>* frames);

// DexYCB result text: image ids (in file order) and keypoints in metres.
struct DexYcbResults {
  std::vector<int> image_ids;
  std::vector<Eigen::Matrix3Xd> keypoints;
};
DexYcbResults ReadDexYcbText(const std::string& path);

// hoikit's JSON.
std::vector<HandFrame> ReadHoikitHandJson(const std::string& path);

// Reads a whole benchmark file (io/base/whole_file.h: kBadInput when missing, kIo when
// unreadable), and Error(kBadInput) when it is empty or only white space.
std::string ReadNonEmptyFile(const std::string& path);

}  // namespace hoikit
