// Object-pose benchmark: the same multi-camera object poses solved with
// seed 004's method and with hoikit's, side by side in one run.
//
// seed 004 (§5.2.2, Eq. 5.3-5.5): cv::LMSolver over (tx, ty, tz, alpha, beta, gamma)
//   with Euler angles (intrinsic z-y-x here), a central finite-difference Jacobian
//   (Eq. 5.5, eps = 1e-6), plain squared loss, started from one camera's PnP (as
//   cv::solvePnP on that camera's markers would give).
// hoikit (tracking/body_pose.h): robust candidates (every camera's PnP) scored on every
//   view, then ceres::TinySolver with autodiff through the camera model over a pose
//   perturbation, Huber loss and outlier re-selection. Timed twice: the whole estimate
//   ("full"), and hoikit's solver alone on the seed's problem (every marker, squared
//   loss, the seed's start) for a like-for-like solver comparison.
//
// Data: the synthetic box of testing/marker_box.h (4 cameras 1920x1080, 20 steps),
// corner noise 0.2 px, optionally a fraction of detections corrupted (wrong id or
// corners displaced by 5-30 px).
//
//   hoikit_track_bench [--steps N] [--noise PX] [--corrupt FRACTION] [--repetitions R]
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "hoikit/core/angles.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/testing/marker_box.h"
#include "hoikit/tracking/body_pose.h"

namespace {

using namespace hoikit;


// Seed 004's SolveObjectPose: residuals of Eq. 5.3 for params (t, alpha, beta, gamma).
class SeedObjectPose : public cv::LMSolver::Callback {
 public:
  explicit SeedObjectPose(const std::vector<BodyView>& views) : views_(views) {
    for (const BodyView& v : views_) count_ += 8 * static_cast<int>(v.markers.size());
  }

  static Rigid3d Pose(const double* p) {
    const Eigen::Matrix3d r = RotationFromEuler(EulerIntrinsicZYX{p[5], p[4], p[3]});
    return Rigid3d(r, Eigen::Vector3d(p[0], p[1], p[2]));
  }

  void Residuals(const double* p, double* out) const {
    const Rigid3d box_from_object = Pose(p);
    int i = 0;
    for (const BodyView& v : views_) {
      const Rigid3d cam_from_object = v.cam_from_ref * box_from_object;
      for (const MarkerCorrespondence& c : v.markers) {
        for (int k = 0; k < 4; ++k) {
          Eigen::Vector3d x = cam_from_object * c.corners_in_world[k];
          if (x.z() < 1e-6) x.z() = 1e-6;  // keep the projection defined
          const Eigen::Vector2d e = v.intrinsics.ImgFromCam(x) - c.corners_px[k];
          out[i++] = e.x();
          out[i++] = e.y();
        }
      }
    }
  }

  bool compute(cv::InputArray param, cv::OutputArray err,
               cv::OutputArray J) const override {
    cv::Mat p = param.getMat();
    const double* pp = p.ptr<double>();
    err.create(count_, 1, CV_64F);
    cv::Mat e = err.getMat();
    Residuals(pp, e.ptr<double>());
    if (J.needed()) {
      J.create(count_, 6, CV_64F);
      cv::Mat jac = J.getMat();
      std::vector<double> plus(count_), minus(count_);
      double q[6];
      for (int j = 0; j < 6; ++j) {
        std::copy(pp, pp + 6, q);
        q[j] = pp[j] + kEps;
        Residuals(q, plus.data());
        q[j] = pp[j] - kEps;
        Residuals(q, minus.data());
        for (int i = 0; i < count_; ++i) {
          jac.at<double>(i, j) = (plus[i] - minus[i]) / (2 * kEps);  // Eq. 5.5
        }
      }
    }
    return true;
  }

 private:
  static constexpr double kEps = 1e-6;
  const std::vector<BodyView>& views_;
  int count_ = 0;
};

Rigid3d SolveSeed(const std::vector<BodyView>& views, const Rigid3d& start) {
  const EulerIntrinsicZYX e = EulerIntrinsicZYXFromRotation(start.RotationMatrix());
  cv::Mat p = (cv::Mat_<double>(6, 1) << start.translation.x(), start.translation.y(),
               start.translation.z(), e.roll, e.pitch, e.yaw);
  cv::Ptr<cv::LMSolver> solver =
      cv::LMSolver::create(cv::makePtr<SeedObjectPose>(views), 100);
  solver->run(p);
  return SeedObjectPose::Pose(p.ptr<double>());
}

// The seed's start: the PnP of the first camera that sees the object.
Rigid3d SeedStart(const std::vector<BodyView>& views) {
  for (const BodyView& v : views) {
    if (v.markers.empty()) continue;
    const MarkerPnpResult pnp = EstimatePoseFromMarkers(v.intrinsics, v.markers, {});
    if (pnp.ok) return v.cam_from_ref.Inverse() * pnp.cam_from_world;
  }
  return Rigid3d();
}

void Corrupt(double fraction, const MarkerMap& object, std::mt19937* rng,
             std::vector<StepDetections>* steps) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<int> ids = object.Ids();
  for (StepDetections& step : *steps) {
    for (auto& camera : step.cameras) {
      for (MarkerDetection& d : *camera) {
        if (u(*rng) >= fraction) continue;
        if (u(*rng) < 0.5) {
          d.id = ids[static_cast<std::size_t>(u(*rng) * ids.size()) % ids.size()];
        } else {
          for (auto& p : d.corners_px) {
            const double a = 2 * std::numbers::pi * u(*rng), m = 5 + 25 * u(*rng);
            p += m * Eigen::Vector2d(std::cos(a), std::sin(a));
          }
        }
      }
    }
  }
}

struct Method {
  const char* name;
  double seconds = 0;  // total over the steps, best repetition
  double rot_max = 0, trans_max = 0, rot_sum = 0, trans_sum = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int steps = 20, repetitions = 5;
  double noise = 0.2, corrupt = 0.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--steps"))
      steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--noise"))
      noise = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--corrupt"))
      corrupt = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repetitions"))
      repetitions = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "usage: hoikit_track_bench [--steps N] [--noise PX] "
                   "[--corrupt FRACTION] [--repetitions R]\n");
      return 2;
    }
  }
  testing::TestSequence s = testing::MakeTestSequence(steps, noise, 7);
  std::mt19937 rng(8);
  if (corrupt > 0) Corrupt(corrupt, s.object_markers, &rng, &s.steps);
  std::vector<std::vector<BodyView>> views;
  std::vector<Rigid3d> starts;
  for (const StepDetections& d : s.steps) {
    views.push_back(MakeBodyViews(s.rig, d, s.object_markers, Rigid3d()));
    starts.push_back(SeedStart(views.back()));
  }
  Method methods[3] = {{"seed 004 (cv::LMSolver, Euler, finite diff.)"},
                       {"hoikit solver (TinySolver, autodiff, same)"},
                       {"hoikit full (robust init + TinySolver)"}};
  for (Method& m : methods) m.seconds = 1e30;
  for (int rep = 0; rep < repetitions; ++rep) {
    for (int k = 0; k < 3; ++k) {
      Method& m = methods[k];
      m.rot_max = m.trans_max = m.rot_sum = m.trans_sum = 0;
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<Rigid3d> poses;
      for (int step = 0; step < steps; ++step) {
        if (k == 0) {
          poses.push_back(SolveSeed(views[step], starts[step]));
        } else {
          BodyPoseOptions options;
          options.per_camera_candidates = k == 2;
          if (k == 1) {  // the seed's problem: every marker, squared loss
            options.pnp.inlier_threshold_px = 1e9;
            options.outlier_px = 1e9;
            options.huber_sigmas = 1e9;
            options.outlier_sigmas = 1e9;
            options.max_obliquity_deg = 90.0;
          }
          const std::vector<Rigid3d> guesses =
              k == 1 ? std::vector<Rigid3d>{starts[step]} : std::vector<Rigid3d>{};
          poses.push_back(EstimateBodyPose(views[step], guesses, options).ref_from_body);
        }
      }
      m.seconds = std::min(
          m.seconds,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      for (int step = 0; step < steps; ++step) {
        const double rot = RotationDistance(poses[step], s.box_from_object[step]) * kDegreesPerRadian;
        const double trans =
            TranslationDistance(poses[step], s.box_from_object[step]) * 1e3;
        m.rot_max = std::max(m.rot_max, rot);
        m.trans_max = std::max(m.trans_max, trans);
        m.rot_sum += rot;
        m.trans_sum += trans;
      }
    }
  }
  std::printf(
      "object poses: %d steps x 4 cameras, noise %.2f px, %.0f %% corrupted, "
      "best of %d\n",
      steps, noise, 100 * corrupt, repetitions);
  std::printf("%-46s %10s %10s %10s %11s %11s\n", "method", "ms/step", "rot max",
              "rot mean", "trans max", "trans mean");
  for (const Method& m : methods) {
    std::printf("%-46s %10.3f %6.4f deg %6.4f deg %8.4f mm %8.4f mm\n", m.name,
                1e3 * m.seconds / steps, m.rot_max, m.rot_sum / steps, m.trans_max,
                m.trans_sum / steps);
  }
  return 0;
}
