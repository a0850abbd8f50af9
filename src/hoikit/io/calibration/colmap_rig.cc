#include "hoikit/io/calibration/colmap_rig.h"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

constexpr double kPixelShift = 0.5;  // COLMAP's pixel centres minus OpenCV's

struct ColmapModel {
  std::string name;
  std::vector<double> params;  // COLMAP's order, COLMAP's principal point
};

ColmapModel ToColmap(const Camera& camera) {
  const std::vector<double>& p = camera.params;
  std::vector<double> params = {p[0], p[1], p[2] + kPixelShift, p[3] + kPixelShift};
  switch (camera.model) {
    case CameraModel::kFisheye:
      params.insert(params.end(), p.begin() + 4, p.begin() + 8);
      return {"OPENCV_FISHEYE", params};
    case CameraModel::kOpenCV:
      if (p[8] == 0.0) {
        params.insert(params.end(), p.begin() + 4, p.begin() + 8);
        return {"OPENCV", params};
      }
      params.insert(params.end(), p.begin() + 4, p.begin() + 9);
      params.insert(params.end(), {0.0, 0.0, 0.0});
      return {"FULL_OPENCV", params};
    case CameraModel::kOpenCVRational:
      params.insert(params.end(), p.begin() + 4, p.end());
      return {"FULL_OPENCV", params};
  }
  return {};
}

// COLMAP's parameters to a hoikit camera; false for a model hoikit cannot hold.
bool FromColmap(const std::string& model, const std::vector<double>& q, Camera* camera,
                std::size_t* expected) {
  const auto make = [&](CameraModel m, double fx, double fy, double cx, double cy,
                        const std::vector<double>& distortion) {
    *camera = Camera::Pinhole(m, camera->width, camera->height, fx, fy, cx - kPixelShift,
                              cy - kPixelShift);
    camera->SetDistortion(distortion);
  };
  static const std::map<std::string, std::size_t> kCounts = {
      {"SIMPLE_PINHOLE", 3}, {"PINHOLE", 4},         {"SIMPLE_RADIAL", 4}, {"RADIAL", 5},
      {"OPENCV", 8},         {"OPENCV_FISHEYE", 8}, {"FULL_OPENCV", 12}};
  const auto count = kCounts.find(model);
  if (count == kCounts.end()) return false;
  *expected = count->second;
  if (q.size() != count->second) return true;  // the caller reports the count
  if (model == "SIMPLE_PINHOLE") make(CameraModel::kOpenCV, q[0], q[0], q[1], q[2], {0, 0, 0, 0, 0});
  if (model == "PINHOLE") make(CameraModel::kOpenCV, q[0], q[1], q[2], q[3], {0, 0, 0, 0, 0});
  if (model == "SIMPLE_RADIAL") make(CameraModel::kOpenCV, q[0], q[0], q[1], q[2], {q[3], 0, 0, 0, 0});
  if (model == "RADIAL") make(CameraModel::kOpenCV, q[0], q[0], q[1], q[2], {q[3], q[4], 0, 0, 0});
  if (model == "OPENCV") {
    make(CameraModel::kOpenCV, q[0], q[1], q[2], q[3], {q[4], q[5], q[6], q[7], 0});
  }
  if (model == "OPENCV_FISHEYE") {
    make(CameraModel::kFisheye, q[0], q[1], q[2], q[3], {q[4], q[5], q[6], q[7]});
  }
  if (model == "FULL_OPENCV") {
    const bool rational = q[9] != 0 || q[10] != 0 || q[11] != 0;
    std::vector<double> d(q.begin() + 4, q.end());
    if (!rational) d.resize(5);
    make(rational ? CameraModel::kOpenCVRational : CameraModel::kOpenCV, q[0], q[1], q[2],
         q[3], d);
  }
  return true;
}

std::string Number(double value) { return fmt::format("{:.17g}", value); }

// Non-comment, non-empty lines with their 1-based numbers; images.txt keeps empty
// POINTS2D lines, so `keep_empty` keeps every non-comment line.
std::vector<std::pair<int, std::string>> DataLines(const std::string& text, bool keep_empty) {
  std::vector<std::pair<int, std::string>> lines;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == '#') continue;
    if (line.find_first_not_of(" \t") == std::string::npos && !keep_empty) continue;
    lines.emplace_back(n, line);
  }
  return lines;
}

}  // namespace

void WriteColmapRig(const fs::path& dir, const Rig& rig) {
  std::string cameras =
      "# Camera list with one line of data per camera:\n"
      "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      "# Written by hoikit (docs/formats.md): principal points in COLMAP's convention "
      "(pixel centres at +0.5)\n";
  std::string images =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# One image per rig camera; the pose is cam_from_rig.\n";
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    const ColmapModel model = ToColmap(c.camera);
    cameras += fmt::format("{} {} {} {}", i + 1, model.name, c.camera.width, c.camera.height);
    for (double v : model.params) cameras += " " + Number(v);
    cameras += "\n";
    const Eigen::Quaterniond& q = c.cam_from_rig.rotation;
    const Eigen::Vector3d& t = c.cam_from_rig.translation;
    images += fmt::format("{} {} {} {} {} {} {} {} {} {}.png\n\n", i + 1, Number(q.w()),
                          Number(q.x()), Number(q.y()), Number(q.z()), Number(t.x()),
                          Number(t.y()), Number(t.z()), i + 1, c.name);
  }
  CreateOutputFolder(dir);
  WriteFileAtomic(dir / "cameras.txt", cameras);
  WriteFileAtomic(dir / "images.txt", images);
}

Rig ReadColmapRig(const fs::path& dir) {
  const fs::path cameras_path = dir / "cameras.txt", images_path = dir / "images.txt";
  const std::string cameras_file = cameras_path.string(), images_file = images_path.string();
  std::map<int, Camera> cameras;
  for (const auto& [n, line] : DataLines(ReadWholeFile(cameras_path), false)) {
    std::istringstream in(line);
    int id = 0;
    std::string model;
    Camera camera;
    if (!(in >> id >> model >> camera.width >> camera.height)) {
      ThrowBadInput("expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS...", {cameras_file, n, "CAMERA_ID"});
    }
    std::vector<double> params;
    for (double v; in >> v;) params.push_back(v);
    std::size_t expected = 0;
    if (!FromColmap(model, params, &camera, &expected)) {
      ThrowBadInput("camera model " + model + " has no hoikit equivalent",
                    {cameras_file, n, "MODEL"},
                    "use OPENCV, FULL_OPENCV, OPENCV_FISHEYE or a pinhole/radial model");
    }
    if (params.size() != expected) {
      ThrowBadInput(fmt::format("{} takes {} parameters, the line has {}", model, expected,
                                params.size()),
                    {cameras_file, n, "PARAMS"});
    }
    try {
      camera.Check();
    } catch (const Error& e) {
      ThrowBadInput(e.message(), {cameras_file, n, "PARAMS"});
    }
    if (!cameras.emplace(id, camera).second) {
      ThrowBadInput("camera id " + std::to_string(id) + " repeated", {cameras_file, n, "CAMERA_ID"});
    }
  }
  Rig rig;
  std::map<int, int> used;
  const auto lines = DataLines(ReadWholeFile(images_path), true);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& [n, line] = lines[k];
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream in(line);
    int image_id = 0, camera_id = 0;
    double qw, qx, qy, qz, tx, ty, tz;
    std::string name;
    if (!(in >> image_id >> qw >> qx >> qy >> qz >> tx >> ty >> tz >> camera_id >> name)) {
      ThrowBadInput("expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME",
                    {images_file, n, "IMAGE_ID"});
    }
    ++k;  // the POINTS2D line
    const auto camera = cameras.find(camera_id);
    if (camera == cameras.end()) {
      ThrowBadInput("camera " + std::to_string(camera_id) + " is not in " + cameras_file,
                    {images_file, n, "CAMERA_ID"});
    }
    ++used[camera_id];
    RigCamera& c = rig.cameras.emplace_back();
    c.name = fs::path(name).stem().string();
    c.camera = camera->second;
    c.cam_from_rig = Rigid3d(Eigen::Quaterniond(qw, qx, qy, qz), Eigen::Vector3d(tx, ty, tz));
  }
  if (rig.cameras.empty()) ThrowBadInput("no image", {images_file, 0, "IMAGE_ID"});
  for (const auto& [id, camera] : cameras) {
    if (!used.count(id)) {
      ThrowBadInput("camera " + std::to_string(id) + " is in no image", {cameras_file, 0, "CAMERA_ID"});
    }
  }
  return rig;
}

}  // namespace hoikit
