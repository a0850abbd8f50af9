#include "hoikit/io/calibration/camera_yaml.h"

#include <cmath>
#include <string>
#include <vector>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr const char* kModelHint =
    "camera_model is one of opencv (5 coefficients k1 k2 p1 "
    "p2 k3), opencv_rational (8) or fisheye (4)";

void WriteCalibrationStats(YamlWriter& w, const CalibrationStats& s) {
  cv::FileStorage& fs = w.fs();
  fs << "calibration_statistics"
     << "{";
  w.Double("rms_px", s.reprojection.rms_px);
  w.Double("mean_px", s.reprojection.mean_px);
  w.Double("median_px", s.reprojection.median_px);
  w.Double("std_px", s.reprojection.std_px);
  w.Double("max_px", s.reprojection.max_px);
  fs << "num_corners" << s.reprojection.count;
  fs << "views_used" << s.views_used;
  fs << "views_rejected" << s.views_rejected;
  if (s.coverage >= 0) w.Double("coverage", s.coverage);
  fs << "views"
     << "[";
  for (const CalibrationView& v : s.views) {
    fs << "{";
    w.String("name", v.name);
    fs << "used" << (v.used ? 1 : 0);
    w.Double("rms_px", v.rms_px);
    fs << "num_corners" << v.num_corners;
    if (!v.reject_reason.empty()) w.String("reject_reason", v.reject_reason);
    fs << "}";
  }
  fs << "]";
  fs << "}";
}

CalibrationStats ReadCalibrationStats(const YamlNode& n) {
  CalibrationStats s;
  s.reprojection.rms_px = n.Double("rms_px");
  s.reprojection.mean_px = n.Double("mean_px");
  s.reprojection.median_px = n.Double("median_px");
  s.reprojection.std_px = n.Double("std_px");
  if (n.Has("max_px")) s.reprojection.max_px = n.Double("max_px");
  s.reprojection.count = n.Int("num_corners");
  s.views_used = n.Int("views_used");
  s.views_rejected = n.Int("views_rejected");
  if (n.Has("coverage")) s.coverage = n.Double("coverage");
  if (n.Has("views")) {
    const YamlNode views = n.Child("views");
    if (!views.node().isSeq()) n.Fail("views", "expected a sequence of maps");
    for (int i = 0; i < static_cast<int>(views.node().size()); ++i) {
      const YamlNode v(views.node()[i], n.file(), views.PathOf(std::to_string(i)));
      CalibrationView view;
      view.name = v.String("name");
      view.used = v.Int("used") != 0;
      view.rms_px = v.Double("rms_px");
      view.num_corners = v.Int("num_corners");
      if (v.Has("reject_reason")) view.reject_reason = v.String("reject_reason");
      s.views.push_back(view);
    }
  }
  return s;
}

}  // namespace

void WriteCameraKeys(YamlWriter& w, const Camera& camera, const CalibrationStats* stats) {
  try {
    camera.Check();
  } catch (const Error& e) {
    throw Error(ErrorKind::kInternal,
                "refusing to write an invalid camera: " + e.message(),
                {w.path().string(), 0, e.where().field});
  }
  cv::FileStorage& fs = w.fs();
  fs << "image_width" << camera.width;
  fs << "image_height" << camera.height;
  fs << "camera_model" << std::string(CameraModelName(camera.model));
  fs << "fisheye_model" << (camera.model == CameraModel::kFisheye ? 1 : 0);
  w.Matrix("camera_matrix", camera.CameraMatrix());
  const std::vector<double> dist = camera.Distortion();
  w.Matrix("distortion_coefficients",
           Eigen::Map<const Eigen::VectorXd>(dist.data(),
                                             static_cast<Eigen::Index>(dist.size())));
  if (stats != nullptr) {
    w.Double("avg_reprojection_error", stats->reprojection.rms_px);
    fs << "nr_of_frames" << stats->views_used;
    WriteCalibrationStats(w, *stats);
  }
}

Intrinsics ReadCameraKeys(const YamlNode& node) {
  Intrinsics out;
  Camera& camera = out.camera;
  camera.width = node.Int("image_width");
  camera.height = node.Int("image_height");
  if (camera.width <= 0) node.Fail("image_width", "must be positive");
  if (camera.height <= 0) node.Fail("image_height", "must be positive");

  const Eigen::MatrixXd k = node.Matrix("camera_matrix", 3, 3);
  if (k(0, 1) != 0.0) {
    node.Fail("camera_matrix", "non-zero skew (row 0, column 1) is not supported");
  }
  if (k(1, 0) != 0.0 || k(2, 0) != 0.0 || k(2, 1) != 0.0 || k(2, 2) != 1.0) {
    node.Fail("camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  if (!(k(0, 0) > 0.0) || !(k(1, 1) > 0.0)) {
    node.Fail("camera_matrix", "focal lengths fx and fy must be positive");
  }

  const Eigen::MatrixXd d = node.Matrix("distortion_coefficients", -1, -1);
  if (d.rows() != 1 && d.cols() != 1) {
    node.Fail("distortion_coefficients", "expected an N x 1 or 1 x N matrix");
  }
  std::vector<double> dist(d.data(), d.data() + d.size());

  if (node.Has("camera_model")) {
    const std::string name = node.String("camera_model");
    if (!ParseCameraModel(name, &camera.model)) {
      node.Fail("camera_model", "unknown camera model '" + name + "'", kModelHint);
    }
  } else if (node.Has("fisheye_model") && node.Int("fisheye_model") != 0) {
    camera.model = CameraModel::kFisheye;
  } else if (dist.size() == 4 || dist.size() == 5) {
    camera.model = CameraModel::kOpenCV;
    dist.resize(5, 0.0);  // OpenCV's 4-coefficient form has k3 = 0
  } else if (dist.size() == 8) {
    camera.model = CameraModel::kOpenCVRational;
  } else {
    node.Fail("distortion_coefficients",
              std::to_string(dist.size()) + " coefficients fit no supported model",
              kModelHint);
  }
  const std::size_t expected = static_cast<std::size_t>(NumParams(camera.model) - 4);
  if (dist.size() != expected) {
    node.Fail("distortion_coefficients",
              "camera model " + std::string(CameraModelName(camera.model)) + " needs " +
                  std::to_string(expected) + " coefficients, found " +
                  std::to_string(dist.size()),
              kModelHint);
  }
  camera.params = {k(0, 0), k(1, 1), k(0, 2), k(1, 2)};
  camera.params.insert(camera.params.end(), dist.begin(), dist.end());

  if (node.Has("calibration_statistics")) {
    out.stats = ReadCalibrationStats(node.Child("calibration_statistics"));
  } else if (node.Has("avg_reprojection_error")) {
    // A file from OpenCV's sample: only the overall RMS (and maybe the view count).
    CalibrationStats stats;
    stats.reprojection.rms_px = node.Double("avg_reprojection_error");
    if (node.Has("nr_of_frames")) stats.views_used = node.Int("nr_of_frames");
    out.stats = stats;
  }
  return out;
}

void WriteReprojectionStats(YamlWriter& w, const std::string& key,
                            const ReprojectionStats& s) {
  cv::FileStorage& fs = w.fs();
  fs << key << "{";
  w.Double("rms_px", s.rms_px);
  w.Double("mean_px", s.mean_px);
  w.Double("median_px", s.median_px);
  w.Double("std_px", s.std_px);
  w.Double("max_px", s.max_px);
  fs << "num_corners" << s.count;
  fs << "num_markers" << s.num_markers;
  fs << "}";
}

ReprojectionStats ReadReprojectionStats(const YamlNode& n) {
  ReprojectionStats s;
  s.rms_px = n.Double("rms_px");
  s.mean_px = n.Double("mean_px");
  s.median_px = n.Double("median_px");
  s.std_px = n.Double("std_px");
  if (n.Has("max_px")) s.max_px = n.Double("max_px");
  s.count = n.Int("num_corners");
  if (n.Has("num_markers")) s.num_markers = n.Int("num_markers");
  return s;
}

}  // namespace hoikit
