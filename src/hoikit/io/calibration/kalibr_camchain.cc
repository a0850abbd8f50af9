#include "hoikit/io/calibration/kalibr_camchain.h"

#include <fmt/format.h>

#include <regex>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

std::string List(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += (i ? ", " : "") + fmt::format("{:.17g}", values[i]);
  }
  return out + "]";
}

// The numbers of a flow sequence at `key` of `node`, exactly `count` of them.
std::vector<double> Numbers(const YamlNode& node, const std::string& key, std::size_t count) {
  const YamlNode child = node.Child(key);
  const cv::FileNode& seq = child.node();
  if (!seq.isSeq() || seq.size() != count) {
    node.Fail(key, fmt::format("expected a list of {} numbers", count));
  }
  std::vector<double> values;
  for (const cv::FileNode& v : seq) {
    if (!v.isReal() && !v.isInt()) node.Fail(key, "expected numbers");
    values.push_back(static_cast<double>(v));
  }
  return values;
}

// Kalibr's compact block sequences indented under their key, and FileStorage's header.
std::string AdaptForFileStorage(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out;
  out << "%YAML:1.0\n---\n";
  bool in_sequence = false;  // after a `key:` line, until the next non-item line
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    const std::size_t indent = l.find_first_not_of(' ');
    const bool item = indent != std::string::npos && l.compare(indent, 2, "- ") == 0;
    if (item && in_sequence) {
      out << "  " << l << "\n";
      continue;
    }
    in_sequence = indent != std::string::npos && l.back() == ':';
    out << l << "\n";
  }
  return out.str();
}

}  // namespace

void WriteKalibrCamchain(const fs::path& path, const Rig& rig) {
  std::string text;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    const std::vector<double>& p = c.camera.params;
    std::string distortion_model;
    std::vector<double> coeffs;
    if (c.camera.model == CameraModel::kFisheye) {
      distortion_model = "equidistant";
      coeffs.assign(p.begin() + 4, p.end());
    } else if (c.camera.model == CameraModel::kOpenCV && p[8] == 0.0) {
      distortion_model = "radtan";
      coeffs.assign(p.begin() + 4, p.begin() + 8);
    } else {
      ThrowUsage("camera " + c.name + ": Kalibr's radtan model has no " +
                     (c.camera.model == CameraModel::kOpenCV ? "k3 (it is " +
                      fmt::format("{:g}", p[8]) + ")" : "rational terms"),
                 "calibrate with --model opencv and k3 fixed at 0, or use another format");
    }
    text += fmt::format("cam{}:\n", i);
    text += "  camera_model: pinhole\n";
    text += "  intrinsics: " + List({p[0], p[1], p[2], p[3]}) + "\n";
    text += "  distortion_model: " + distortion_model + "\n";
    text += "  distortion_coeffs: " + List(coeffs) + "\n";
    if (i > 0) {
      const Rigid3d cn_from_cnm1 = c.cam_from_rig * rig.cameras[i - 1].cam_from_rig.Inverse();
      const Eigen::Matrix4d t = cn_from_cnm1.ToMatrix4();
      text += "  T_cn_cnm1:\n";
      for (int r = 0; r < 4; ++r) {
        text += "  - " + List({t(r, 0), t(r, 1), t(r, 2), t(r, 3)}) + "\n";
      }
      text += fmt::format("  cam_overlaps: [{}]\n", i - 1);
    }
    text += fmt::format("  resolution: [{}, {}]\n", c.camera.width, c.camera.height);
    text += "  rostopic: /" + c.name + "/image_raw\n";
  }
  WriteFileAtomic(path, text);
}

Rig ReadKalibrCamchain(const fs::path& path) {
  const YamlFile file = YamlFile::FromText(path, AdaptForFileStorage(ReadWholeFile(path)));
  const YamlNode root = YamlNode::Root(file);
  Rig rig;
  for (int i = 0;; ++i) {
    const std::string key = "cam" + std::to_string(i);
    if (!root.Has(key)) break;
    const YamlNode cam = root.Child(key);
    const std::string model = cam.String("camera_model");
    if (model != "pinhole") {
      cam.Fail("camera_model", "'" + model + "' has no hoikit equivalent (pinhole only)");
    }
    const std::vector<double> k = Numbers(cam, "intrinsics", 4);
    const std::vector<double> size = Numbers(cam, "resolution", 2);
    const std::string distortion = cam.String("distortion_model");
    RigCamera& c = rig.cameras.emplace_back();
    CameraModel hoikit_model = CameraModel::kOpenCV;
    std::vector<double> coeffs = Numbers(cam, "distortion_coeffs", 4);
    if (distortion == "radtan") {
      coeffs.push_back(0.0);
    } else if (distortion == "equidistant") {
      hoikit_model = CameraModel::kFisheye;
    } else {
      cam.Fail("distortion_model",
               "'" + distortion + "' has no hoikit equivalent (radtan or equidistant)");
    }
    c.camera = Camera::Pinhole(hoikit_model, static_cast<int>(size[0]),
                               static_cast<int>(size[1]), k[0], k[1], k[2], k[3]);
    c.camera.SetDistortion(coeffs);
    try {
      c.camera.Check();
    } catch (const Error& e) {
      cam.Fail("intrinsics", e.message());
    }
    c.name = key;
    if (cam.Has("rostopic")) {
      static const std::regex kTopic("/([A-Za-z_][A-Za-z0-9_-]*)/image_raw");
      std::smatch match;
      const std::string topic = cam.String("rostopic");
      if (std::regex_match(topic, match, kTopic)) c.name = match[1];
    }
    if (i == 0) continue;
    const Eigen::MatrixXd t = [&] {
      const YamlNode rows = cam.Child("T_cn_cnm1");
      if (!rows.node().isSeq() || rows.node().size() != 4) {
        cam.Fail("T_cn_cnm1", "expected 4 rows of 4 numbers");
      }
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r) {
        const cv::FileNode row = rows.node()[r];
        if (!row.isSeq() || row.size() != 4) cam.Fail("T_cn_cnm1", "expected 4 rows of 4 numbers");
        for (int col = 0; col < 4; ++col) m(r, col) = static_cast<double>(row[col]);
      }
      return Eigen::MatrixXd(m);
    }();
    if (!t.allFinite() || (t.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
      cam.Fail("T_cn_cnm1", "not a rigid transform (last row must be 0 0 0 1)");
    }
    c.cam_from_rig = Rigid3d(Eigen::Matrix3d(t.topLeftCorner(3, 3)), t.topRightCorner(3, 1)) *
                     rig.cameras[i - 1].cam_from_rig;
  }
  if (rig.cameras.empty()) root.Fail("cam0", "no camera (cam0, cam1, ...)");
  return rig;
}

}  // namespace hoikit
