#include "hoikit/sim/board_rig_world.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/look_at.h"
#include "hoikit/sim/board_texture.h"

namespace hoikit {
namespace {

// Lens profiles cycled over the cameras: a rig mixes a wide lens with longer ones.
// Longer lenses have milder distortion coefficients.
constexpr std::array<double, 4> kFocalScale = {1.0, 1.25, 1.1, 1.4};
constexpr std::array<double, 4> kRadialScale = {1.0, 0.7, 0.85, 0.55};
// Camera heights on the arc (stage y, metres; y is down): a real rig is rarely level.
constexpr std::array<double, 4> kHeight = {-0.10, 0.04, -0.02, 0.08};

// A camera looking from `position` at `target` (stage frame), image "down" close to
// the stage's y, with a small roll.
Rigid3d StageFromCamera(const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                        double roll) {
  // Image "up" is the stage's -y.
  const Eigen::Matrix3d r =
      WorldFromCamRotationLookingAt(position, target, -Eigen::Vector3d::UnitY());
  return Rigid3d(Eigen::Matrix3d(r * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ())),
                 position);
}

// A room around the rig (ref frame): floor, ceiling and four walls facing inwards, so
// every pixel sees a surface, with two lamps.
Scene MakeRoom(const Rigid3d& ref_from_stage) {
  Scene room;
  Texture wall;
  wall.albedo = 0.35f;
  wall.grain = 0.04f;
  // The room in the stage frame: 6 m wide, 3 m high (floor 1.2 m below the volume's
  // centre), from 2.5 m behind the cameras to 2.5 m behind the volume.
  const Eigen::Vector3d dims(6.0, 3.0, 5.8);
  const Rigid3d stage_from_room(Eigen::Quaterniond::Identity(),
                                Eigen::Vector3d(0.0, -0.3, -0.4));
  for (int face = 0; face < 6; ++face) {
    Quad q = CuboidFace(dims, face);
    // Turn the outward face inwards: swapping u and v flips axis_v x axis_u.
    std::swap(q.axis_u, q.axis_v);
    std::swap(q.size_u, q.size_v);
    q.texture = wall;
    q.texture.albedo = face == 2 ? 0.25f : (face == 3 ? 0.45f : 0.35f);  // floor darker
    q.body = "room";
    room.quads.push_back(q.Transformed(ref_from_stage * stage_from_room));
  }
  room.ambient = 0.55;
  room.lights = {{ref_from_stage * Eigen::Vector3d(0.8, -1.0, -0.6), 0.35},
                 {ref_from_stage * Eigen::Vector3d(-1.2, -0.8, 0.4), 0.2}};
  room.light_min_distance = 0.3;
  return room;
}

}  // namespace

void BoardRigWorldOptions::Check() const {
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, cameras, cameras >= 2 && cameras <= 8);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, moments, moments >= 3 && moments <= 1000);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, arc_radius_m,
                      arc_radius_m >= 0.3 && arc_radius_m <= 5.0);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, arc_span_rad,
                      arc_span_rad > 0.0 && arc_span_rad <= 2.0);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, volume_half_x_m, volume_half_x_m >= 0.0);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, volume_half_y_m, volume_half_y_m >= 0.0);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, volume_half_z_m,
                      volume_half_z_m >= 0.0 && volume_half_z_m < 0.5 * arc_radius_m);
  HOIKIT_CHECK_OPTION(BoardRigWorldOptions, shared_max_tilt_rad,
                      shared_max_tilt_rad >= 0.0 && shared_max_tilt_rad < 1.0);
  lens.Check();
  board.Check();
  if (target) target->Check();
}

bool BoardFullyInView(const Camera& camera, double valid_radius, const Chessboard& board,
                      const Rigid3d& cam_from_board, double margin_px) {
  // The board's front normal is -z of its frame; it must point back at the camera.
  const Eigen::Vector3d centre_in_cam =
      cam_from_board * Eigen::Vector3d((board.cols - 1) * board.square_m / 2,
                                       (board.rows - 1) * board.square_m / 2, 0);
  const Eigen::Vector3d normal_in_cam = -cam_from_board.RotationMatrix().col(2);
  if (normal_in_cam.dot(-centre_in_cam.normalized()) < std::cos(60.0 * M_PI / 180.0)) {
    return false;
  }
  // Every inner corner, and the outline of the squares (sampled: distorted edges
  // bulge), which a detector needs to see whole.
  std::vector<Eigen::Vector3d> points = SquaresOutline(board);
  for (int i = 0; i < board.NumCorners(); ++i) points.push_back(board.CornerInBoard(i));
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d x = cam_from_board * p;
    if (x.z() < 0.05) return false;
    if (std::hypot(x.x() / x.z(), x.y() / x.z()) > 0.97 * valid_radius) return false;
    if (!camera.IsInside(camera.ImgFromCam(x), margin_px)) return false;
  }
  return true;
}

Scene BoardRigWorld::SceneAtMoment(int moment) const {
  Scene scene = room;
  const Quad board = options.target ? PrintedBoardQuad(*options.target,
                                                       options.board.board_margin_m)
                                    : BoardQuad(options.board);
  scene.quads.push_back(board.Transformed(moments[moment].ref_from_board));
  return scene;
}

BoardRigWorld MakeBoardRigWorld(const BoardRigWorldOptions& requested) {
  requested.Check();
  // The moments are placed for a chessboard: the target's proxy.
  const BoardProxy proxy = ChessboardProxy(requested.Target());
  BoardRigWorldOptions options = requested;
  options.board.board = proxy.chessboard;
  BoardRigWorld world;
  world.options = requested;
  const int n = options.cameras;
  const Chessboard& board = options.board.board;

  // Cameras on the arc, aimed at the volume's centre within about a degree.
  Rng layout(options.seed, 7000);
  std::vector<Rigid3d> stage_from_cam;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int c = 0; c < n; ++c) {
    const double angle = -options.arc_span_rad / 2 + options.arc_span_rad * c / (n - 1);
    const Eigen::Vector3d position(
        options.arc_radius_m * std::sin(angle) + layout.Uniform(-0.01, 0.01),
        kHeight[c % 4] + layout.Uniform(-0.02, 0.02),
        -options.arc_radius_m * std::cos(angle) + layout.Uniform(-0.01, 0.01));
    const Eigen::Vector3d aim(layout.Uniform(-0.015, 0.015),
                              layout.Uniform(-0.015, 0.015),
                              layout.Uniform(-0.015, 0.015));
    stage_from_cam.push_back(StageFromCamera(position, aim, layout.Uniform(-0.03, 0.03)));
    centroid += position / n;
  }
  world.ref_from_stage = stage_from_cam[0].Inverse();
  for (int c = 0; c < n; ++c) {
    WideCameraOptions lens = options.lens;
    lens.focal_over_width *= kFocalScale[c % 4];
    lens.k1 *= kRadialScale[c % 4];
    lens.k2 *= kRadialScale[c % 4];
    lens.k3 *= kRadialScale[c % 4];
    RigCamera camera;
    camera.name = "cam" + std::to_string(c);
    camera.camera = MakeWideCamera(lens, options.seed, c);
    camera.cam_from_rig = stage_from_cam[c].Inverse() * world.ref_from_stage.Inverse();
    world.rig.cameras.push_back(camera);
    world.valid_radius.push_back(MonotonicRadius(camera.camera));
  }
  world.room = MakeRoom(world.ref_from_stage);

  auto full_views = [&](const Rigid3d& ref_from_board) {
    std::vector<bool> full(n);
    for (int c = 0; c < n; ++c) {
      const RigCamera& cam = world.rig.cameras[c];
      full[c] = BoardFullyInView(cam.camera, world.valid_radius[c], board,
                                 cam.cam_from_rig * ref_from_board,
                                 options.board.edge_margin_px);
    }
    return full;
  };
  const Eigen::Vector3d board_centre((board.cols - 1) * board.square_m / 2,
                                     (board.rows - 1) * board.square_m / 2, 0);

  // Shared moments: 1 in 3.
  const int num_shared = (options.moments + 2) / 3;
  std::vector<BoardMoment> shared;
  for (int k = 0; k < num_shared; ++k) {
    Rng rng(options.seed, 8000 + k);
    BoardMoment best;
    int best_seen = -1;
    for (int attempt = 0; attempt < 60 && best_seen < n; ++attempt) {
      const Eigen::Vector3d at(rng.Uniform(-1, 1) * options.volume_half_x_m,
                               rng.Uniform(-1, 1) * options.volume_half_y_m,
                               rng.Uniform(-1, 1) * options.volume_half_z_m);
      // Facing the cameras' centroid (board z away from it), then tilted and rolled
      // as a hand holds it.
      const Eigen::Matrix3d facing =
          WorldFromCamRotationLookingAt(centroid, at, -Eigen::Vector3d::UnitY());
      const double t = options.shared_max_tilt_rad;
      const Eigen::Matrix3d r =
          facing * (Eigen::AngleAxisd(rng.Uniform(-0.3, 0.3), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rng.Uniform(-t, t), Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(rng.Uniform(-t, t), Eigen::Vector3d::UnitY()))
                       .toRotationMatrix();
      const Rigid3d stage_from_board(r, at - r * board_centre);
      BoardMoment moment;
      moment.ref_from_board = world.ref_from_stage * stage_from_board;
      moment.full_view = full_views(moment.ref_from_board);
      const int seen = static_cast<int>(
          std::count(moment.full_view.begin(), moment.full_view.end(), true));
      if (seen > best_seen) {
        best_seen = seen;
        best = moment;
      }
    }
    shared.push_back(best);
  }

  // Coverage moments: the rest, round-robin over the cameras, each pushed into the
  // outer zones of its camera's image in turn (MakeCalibBoardPoses' zones 1..8).
  const int num_coverage = options.moments - num_shared;
  std::vector<std::vector<Rigid3d>> cam_from_board(n);
  for (int c = 0; c < n; ++c) {
    const int mine = num_coverage / n + (c < num_coverage % n ? 1 : 0);
    CalibViewsOptions views = options.board;
    views.views = mine + (mine + 7) / 8 + 1;  // room for the skipped centre zones
    const std::vector<Rigid3d> poses = MakeCalibBoardPoses(
        world.rig.cameras[c].camera, world.valid_radius[c], views, options.seed, 100 + c);
    for (std::size_t v = 0;
         v < poses.size() && static_cast<int>(cam_from_board[c].size()) < mine; ++v) {
      if (v % 9 != 0) cam_from_board[c].push_back(poses[v]);
    }
  }
  std::vector<BoardMoment> coverage;
  for (int k = 0; k < num_coverage; ++k) {
    const int c = k % n;
    BoardMoment moment;
    moment.target_camera = c;
    moment.ref_from_board =
        world.rig.cameras[c].cam_from_rig.Inverse() * cam_from_board[c][k / n];
    moment.full_view = full_views(moment.ref_from_board);
    coverage.push_back(moment);
  }

  // Interleaved: shared, coverage, coverage, shared, ...
  std::size_t s = 0, v = 0;
  while (s < shared.size() || v < coverage.size()) {
    if (s < shared.size()) world.moments.push_back(shared[s++]);
    for (int i = 0; i < 2 && v < coverage.size(); ++i)
      world.moments.push_back(coverage[v++]);
  }
  // From the proxy chessboard's frame to the target's.
  for (BoardMoment& moment : world.moments) {
    moment.ref_from_board = moment.ref_from_board * proxy.proxy_from_board;
  }
  return world;
}

}  // namespace hoikit
