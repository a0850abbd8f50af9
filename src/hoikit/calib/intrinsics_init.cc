#include "hoikit/calib/intrinsics_init.h"

#include <cfloat>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// cv::calibrateCamera's Levenberg-Marquardt solves the normal equations of all views'
// poses at once by SVD (cubic in 6 x views + 14 parameters, up to 100 iterations):
// 40 views of 45 ChArUco corners took 0.5 s per camera, a quarter of the CPU time of a
// 4-camera calibration. 12 views spread over the sequence initialise the camera as
// well for the Ceres refinement that follows on every view (the same rig to 1e-12 px on
// the 4-camera ChArUco set), for an eighth of the cost.
constexpr std::size_t kMaxInitViews = 12;

Rigid3d PoseFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rotation(i, j) = r(i, j);
  }
  return Rigid3d(rotation, Eigen::Vector3d(tvec[0], tvec[1], tvec[2]));
}

struct CvViews {
  std::vector<std::vector<cv::Point3d>> object;
  std::vector<std::vector<cv::Point2d>> image;
};

CvViews ToCv(const std::vector<BoardView>& views) {
  CvViews cv_views;
  for (const BoardView& view : views) {
    auto& object = cv_views.object.emplace_back();
    auto& image = cv_views.image.emplace_back();
    for (std::size_t i = 0; i < view.pixels.size(); ++i) {
      const Eigen::Vector3d& x = view.points_in_board[i];
      object.emplace_back(x.x(), x.y(), x.z());
      image.emplace_back(view.pixels[i].x(), view.pixels[i].y());
    }
  }
  return cv_views;
}

// The views calibrateCamera initialises from: all of them up to kMaxInitViews, else
// kMaxInitViews spread evenly over the sequence (first and last included).
std::vector<std::size_t> InitViewSubset(std::size_t num_views) {
  std::vector<std::size_t> subset;
  if (num_views <= kMaxInitViews) {
    for (std::size_t v = 0; v < num_views; ++v) subset.push_back(v);
    return subset;
  }
  for (std::size_t i = 0; i < kMaxInitViews; ++i) {
    subset.push_back(i * (num_views - 1) / (kMaxInitViews - 1));
  }
  return subset;
}

// calibrateCamera on float copies (its planar initialisation wants CV_32F) of the
// subset of views; the other views' poses by solvePnP with that camera.
IntrinsicsInit CalibrateRadTan(const CvViews& cv_views, int width, int height,
                               CameraModel model) {
  const std::vector<std::size_t> subset = InitViewSubset(cv_views.object.size());
  std::vector<std::vector<cv::Point3f>> object(subset.size());
  std::vector<std::vector<cv::Point2f>> image(subset.size());
  for (std::size_t s = 0; s < subset.size(); ++s) {
    for (const auto& p : cv_views.object[subset[s]]) object[s].emplace_back(p);
    for (const auto& p : cv_views.image[subset[s]]) image[s].emplace_back(p);
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  const int flags = model == CameraModel::kOpenCVRational ? cv::CALIB_RATIONAL_MODEL : 0;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100,
                                  DBL_EPSILON);
  IntrinsicsInit init;
  init.rms_px = cv::calibrateCamera(object, image, cv::Size(width, height), k, d, rvecs,
                                    tvecs, flags, criteria);
  init.method = "cv::calibrateCamera";
  init.camera =
      Camera::Pinhole(model, width, height, k.at<double>(0, 0), k.at<double>(1, 1),
                      k.at<double>(0, 2), k.at<double>(1, 2));
  std::vector<double> dist(NumParams(model) - 4, 0.0);
  const int n = static_cast<int>(std::min<std::size_t>(dist.size(), d.total()));
  for (int i = 0; i < n; ++i) dist[i] = d.at<double>(i);
  init.camera.SetDistortion(dist);
  init.cam_from_board.resize(cv_views.object.size());
  std::vector<bool> done(cv_views.object.size(), false);
  for (std::size_t s = 0; s < subset.size(); ++s) {
    init.cam_from_board[subset[s]] = PoseFromRvecTvec(rvecs[s], tvecs[s]);
    done[subset[s]] = true;
  }
  for (std::size_t v = 0; v < cv_views.object.size(); ++v) {
    if (done[v]) continue;
    cv::Vec3d rvec, tvec;
    cv::solvePnP(cv_views.object[v], cv_views.image[v], k, d, rvec, tvec, false,
                 cv::SOLVEPNP_ITERATIVE);
    init.cam_from_board[v] = PoseFromRvecTvec(rvec, tvec);
  }
  return init;
}

IntrinsicsInit CalibrateFisheye(const CvViews& cv_views, int width, int height) {
  cv::Matx33d k;
  cv::Vec4d d;
  std::vector<cv::Vec3d> rvecs, tvecs;
  const int flags = cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100,
                                  DBL_EPSILON);
  IntrinsicsInit init;
  init.rms_px =
      cv::fisheye::calibrate(cv_views.object, cv_views.image, cv::Size(width, height), k,
                             d, rvecs, tvecs, flags, criteria);
  init.method = "cv::fisheye::calibrate";
  init.camera = Camera::Pinhole(CameraModel::kFisheye, width, height, k(0, 0), k(1, 1),
                                k(0, 2), k(1, 2));
  init.camera.SetDistortion({d[0], d[1], d[2], d[3]});
  for (std::size_t v = 0; v < rvecs.size(); ++v) {
    init.cam_from_board.push_back(PoseFromRvecTvec(rvecs[v], tvecs[v]));
  }
  return init;
}

}  // namespace

IntrinsicsInit InitializeIntrinsics(const std::vector<BoardView>& views, int width,
                                    int height, CameraModel model) {
  const CvViews cv_views = ToCv(views);
  try {
    if (model != CameraModel::kFisheye) {
      return CalibrateRadTan(cv_views, width, height, model);
    }
    try {
      IntrinsicsInit init = CalibrateFisheye(cv_views, width, height);
      if (init.cam_from_board.size() == views.size() && std::isfinite(init.rms_px)) {
        return init;
      }
    } catch (const cv::Exception&) {
      // cv::fisheye::calibrate gives up on some view sets; fall back below.
    }
    // Pinhole initialisation: K and the board poses from calibrateCamera, fisheye
    // coefficients zero; the Ceres refinement takes it from there.
    IntrinsicsInit radtan =
        CalibrateRadTan(cv_views, width, height, CameraModel::kOpenCV);
    IntrinsicsInit init = radtan;
    init.camera =
        Camera::Pinhole(CameraModel::kFisheye, width, height, radtan.camera.fx(),
                        radtan.camera.fy(), radtan.camera.cx(), radtan.camera.cy());
    init.method = "cv::calibrateCamera (fisheye fallback)";
    return init;
  } catch (const cv::Exception& e) {
    ThrowBadInput(std::string("OpenCV could not initialise the calibration: ") + e.what(),
                  {}, "check that the views show the whole board in varied poses");
  }
}

}  // namespace hoikit
