// ChArUco and AprilGrid detection against the renderer's ground truth (1280x720 wide
// lens, the board at the nine zones of calib_views.h and pushed half out of the
// image; views rendered once): the corners found carry their true ids, lie within a tenth of a pixel of
// the truth and carry no bias, and OpenCV 4.6's interpolateCornersCharuco is shown to
// be biased by about +0.5 px in x and y (which is why hoikit does not use it).
#include "hoikit/detect/board_detection.h"

#include <gtest/gtest.h>

#include <opencv2/aruco/charuco.hpp>

#include "hoikit/markers/aruco_dictionary.h"
#include "hoikit/sim/board_texture.h"
#include "hoikit/sim/camera_rays.h"
#include "hoikit/sim/render.h"
#include "hoikit/sim/visible_corners.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {
namespace {

struct RenderedBoardView {
  cv::Mat image;
  std::map<int, Eigen::Vector2d> truth;  // visible corners by id
};

// Offsets of detected corners from the truth.
struct Offsets {
  int corners = 0;
  int wrong_ids = 0;  // detected where the truth has no visible corner
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double rms_px = 0.0;
  double max_px = 0.0;

  void Add(const std::map<int, Eigen::Vector2d>& truth, int id, const Eigen::Vector2d& px) {
    const auto it = truth.find(id);
    if (it == truth.end()) {
      ++wrong_ids;
      return;
    }
    const Eigen::Vector2d d = px - it->second;
    mean += d;
    rms_px += d.squaredNorm();
    max_px = std::max(max_px, d.norm());
    ++corners;
  }
  void Finish() {
    if (corners == 0) return;
    mean /= corners;
    rms_px = std::sqrt(rms_px / corners);
  }
};

// Renders each board's views once for the whole suite.
class BoardDetection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    WideCameraOptions lens;
    lens.width = 1280;
    lens.height = 720;
    camera_ = new Camera(MakeWideCamera(lens, 3, 0));
    rays_ = new CameraRays(PrecomputeCameraRays(*camera_, {}, 3));
  }
  static void TearDownTestSuite() {
    delete camera_;
    delete rays_;
  }

  // Six zone views and three with the board pushed partly out of the image.
  static const std::vector<RenderedBoardView>& Views(const CalibrationBoard& board) {
    static std::map<std::string, std::vector<RenderedBoardView>> cache;
    std::vector<RenderedBoardView>& views = cache[board.ToString()];
    if (!views.empty()) return views;
    const BoardProxy proxy = ChessboardProxy(board);
    CalibViewsOptions calib;
    calib.board = proxy.chessboard;
    calib.views = 6;
    std::vector<Rigid3d> poses =
        MakeCalibBoardPoses(*camera_, rays_->valid_radius, calib, 5, 0);
    for (int k = 0; k < 3; ++k) {
      Rigid3d shifted = poses[k];
      const double width = proxy.chessboard.cols * proxy.chessboard.square_m;
      shifted.translation += Eigen::Vector3d((k == 1 ? -0.6 : 0.6) * width,
                                             (k == 2 ? 0.4 : 0.0) * width, 0.0);
      poses.push_back(shifted);
    }
    for (std::size_t v = 0; v < poses.size(); ++v) {
      const Rigid3d cam_from_board = poses[v] * proxy.proxy_from_board;
      const Scene scene = MakeBoardScene(board, 0.01, cam_from_board);
      RenderedBoardView& view = views.emplace_back();
      view.image = RenderImage(scene, *rays_, Rigid3d(), RenderOptions(), 100 + v);
      const Eigen::Vector3d normal =
          cam_from_board.RotationMatrix() * board.FrontNormalInBoard();
      for (int id = 0; id < board.NumCorners(); ++id) {
        Eigen::Vector2d px;
        if (IsPointVisible(scene, Rigid3d(), *camera_, rays_->valid_radius,
                           cam_from_board * board.CornerInBoard(id), normal, &px)) {
          view.truth[id] = px;
        }
      }
    }
    return views;
  }

  static Offsets Detect(const CalibrationBoard& board, int* partial_views) {
    Offsets offsets;
    *partial_views = 0;
    for (const RenderedBoardView& view : Views(board)) {
      const auto corners = DetectBoard(view.image, board, BoardDetectionOptions());
      if (!corners) continue;
      for (std::size_t i = 0; i < corners->size(); ++i) {
        offsets.Add(view.truth, corners->ids[i], corners->pixels[i]);
      }
      *partial_views += static_cast<int>(view.truth.size()) < board.NumCorners();
    }
    offsets.Finish();
    return offsets;
  }

  static Camera* camera_;
  static CameraRays* rays_;
};

Camera* BoardDetection::camera_ = nullptr;
CameraRays* BoardDetection::rays_ = nullptr;

const CharucoBoard kCharuco{9, 7, 0.03, 0.0225, "DICT_6X6_1000", false};

void ExpectAccurateAndUnbiased(const Offsets& o, int min_corners) {
  EXPECT_GE(o.corners, min_corners);
  EXPECT_EQ(o.wrong_ids, 0);
  EXPECT_LT(o.rms_px, 0.1);
  EXPECT_LT(o.max_px, 0.5);
  // The bias test: a +0.5 px offset (OpenCV 4.6's) would be 10 times this.
  EXPECT_LT(std::abs(o.mean.x()), 0.05);
  EXPECT_LT(std::abs(o.mean.y()), 0.05);
}

TEST_F(BoardDetection, CharucoCornersAreTrueAndUnbiased) {
  int partial = 0;
  const Offsets o = Detect(kCharuco, &partial);
  std::printf("ChArUco: %d corners, mean (%+.4f, %+.4f) px, RMS %.4f px, max %.3f px, "
              "%d partial views\n",
              o.corners, o.mean.x(), o.mean.y(), o.rms_px, o.max_px, partial);
  ExpectAccurateAndUnbiased(o, 250);
  EXPECT_GE(partial, 2);
}

TEST_F(BoardDetection, AprilGridCornersAreTrueAndUnbiased) {
  int partial = 0;
  const Offsets o = Detect(AprilGrid{6, 5, 0.03, 0.3, 2}, &partial);
  std::printf("AprilGrid: %d corners, mean (%+.4f, %+.4f) px, RMS %.4f px, max %.3f px, "
              "%d partial views\n",
              o.corners, o.mean.x(), o.mean.y(), o.rms_px, o.max_px, partial);
  ExpectAccurateAndUnbiased(o, 250);
  EXPECT_GE(partial, 2);
}

// OpenCV 4.6's own ChArUco corners on the same views: their mean offset from the
// truth is about +0.5 px in x and y. Should a later OpenCV drop the offset, this test
// fails and the detector's comment must be revised.
TEST_F(BoardDetection, OpenCvInterpolatedCharucoCornersAreOffsetByHalfAPixel) {
  const CharucoBoard& spec = kCharuco;
  const auto dictionary = cv::aruco::getPredefinedDictionary(ArucoDictionaryId(spec.dictionary));
  const auto cv_board = cv::aruco::CharucoBoard::create(spec.cols, spec.rows,
                                                        spec.square_m, spec.marker_m, dictionary);
  Offsets o;
  for (const RenderedBoardView& view : Views(spec)) {
    std::vector<std::vector<cv::Point2f>> marker_corners;
    std::vector<int> marker_ids;
    cv::aruco::detectMarkers(view.image, dictionary, marker_corners, marker_ids);
    if (marker_ids.empty()) continue;
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, view.image, cv_board,
                                         corners, ids);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      o.Add(view.truth, ids[i], Eigen::Vector2d(corners[i].x, corners[i].y));
    }
  }
  o.Finish();
  std::printf("OpenCV interpolateCornersCharuco: %d corners, mean (%+.4f, %+.4f) px, RMS "
              "%.4f px\n",
              o.corners, o.mean.x(), o.mean.y(), o.rms_px);
  EXPECT_GE(o.corners, 150);
  EXPECT_NEAR(o.mean.x(), 0.5, 0.15);
  EXPECT_NEAR(o.mean.y(), 0.5, 0.15);
}

}  // namespace
}  // namespace hoikit
