#include "hoikit/io/calibration/rig_yaml.h"

#include <set>
#include <sstream>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/camera_yaml.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/tracking/pose_check.h"

namespace hoikit {

void WriteRigYaml(const std::filesystem::path& path, const RigFile& rig) {
  const auto fail = [&](const std::string& what, const std::string& field) {
    throw Error(ErrorKind::kInternal, what, {path.string(), 0, field});
  };
  if (!IsPlainName(rig.frame))
    fail("rig frame '" + rig.frame + "' is not a plain name", "rig_frame");
  std::set<std::string> names;
  for (const RigCamera& c : rig.rig.cameras) {
    if (!IsPlainName(c.name))
      fail("camera name '" + c.name + "' is not a plain name", "cameras");
    if (!names.insert(c.name).second)
      fail("camera '" + c.name + "' appears twice", "cameras");
  }
  const std::string pose_key = "cam_from_" + rig.frame;
  YamlWriter w(path);
  cv::FileStorage& fs = w.fs();
  w.Comment(
      " hoikit rig: per camera the intrinsics (keys of OpenCV's calibration "
      "sample) and");
  w.Comment(" " + pose_key + " = [R t; 0 0 0 1], x_in_cam = R x_in_" + rig.frame +
            " + t, metres.");
  fs << "rig_frame" << rig.frame;
  fs << "camera_names"
     << "[:";
  for (const RigCamera& c : rig.rig.cameras) fs << c.name;
  fs << "]";
  fs << "cameras"
     << "{";
  for (const RigCamera& c : rig.rig.cameras) {
    fs << c.name << "{";
    const auto calib = rig.calibration.find(c.name);
    WriteCameraKeys(w, c.camera,
                    calib == rig.calibration.end() ? nullptr : &calib->second);
    WriteRigidMatrix(w, pose_key, c.cam_from_rig);
    const auto locate = rig.locate.find(c.name);
    if (locate != rig.locate.end()) {
      WriteReprojectionStats(w, "locate_statistics", locate->second);
    }
    fs << "}";
  }
  fs << "}";
  w.Commit();
}

void WriteRigYaml(const std::filesystem::path& path, const Rig& rig) {
  RigFile file;
  file.rig = rig;
  WriteRigYaml(path, file);
}

RigFile ReadRigYaml(const std::filesystem::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  RigFile out;
  out.frame = root.String("rig_frame");
  if (!IsPlainName(out.frame))
    root.Fail("rig_frame", "expected a plain name such as box");
  const std::vector<std::string> names = root.Strings("camera_names");
  if (names.empty()) root.Fail("camera_names", "the rig has no cameras");
  const YamlNode cameras = root.Child("cameras");
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!seen.insert(name).second)
      root.Fail("camera_names", "camera '" + name + "' appears twice");
    const YamlNode node = cameras.Child(name);
    Intrinsics intrinsics = ReadCameraKeys(node);
    RigCamera camera;
    camera.name = name;
    camera.camera = std::move(intrinsics.camera);
    camera.cam_from_rig = ReadRigidMatrix(node, "cam_from_" + out.frame);
    // Metres: a camera further than this from the rig's origin is a unit mistake or a
    // corrupt value (1e300), not a rig hoikit can measure with.
    constexpr double kMaxTranslationM = 1e3;
    const double distance_m = camera.cam_from_rig.translation.stableNorm();
    if (!(distance_m <= kMaxTranslationM)) {
      std::ostringstream what;
      what << "translation of " << distance_m << " m: more than " << kMaxTranslationM
           << " m from the rig origin";
      node.Fail("cam_from_" + out.frame, what.str(), "translations are in metres");
    }
    if (intrinsics.stats) out.calibration[name] = *intrinsics.stats;
    if (node.Has("locate_statistics")) {
      out.locate[name] = ReadReprojectionStats(node.Child("locate_statistics"));
    }
    out.rig.cameras.push_back(std::move(camera));
  }
  for (const std::string& key : cameras.Keys()) {
    if (!seen.count(key)) {
      cameras.Fail(key, "camera is not listed in camera_names",
                   "add it to camera_names or remove it");
    }
  }
  return out;
}

}  // namespace hoikit
