#include "hoikit/sim/board_texture.h"

#include <algorithm>

#include "hoikit/sim/aruco_pattern.h"

namespace hoikit {
namespace {

// A tag's cells with `border_bits` black cells around its data (ArucoCells has one).
MarkerPatch AprilTagPatch(const AprilGrid& grid, int id, double u0, double v0) {
  MarkerPatch patch = MakeMarkerPatch(AprilGrid::kDictionary, id, u0, v0, grid.tag_m, 0.0);
  const int extra = grid.border_bits - 1;
  if (extra == 0) return patch;
  const int n = patch.cells, wide = n + 2 * extra;
  std::vector<std::uint8_t> bits(wide * wide, 0);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) bits[(r + extra) * wide + c + extra] = patch.bits[r * n + c];
  }
  patch.cells = wide;
  patch.bits = std::move(bits);
  return patch;
}

// A black square of side `side` at (u0, v0): a one-cell dark patch.
MarkerPatch DarkSquare(double u0, double v0, double side) {
  MarkerPatch patch;
  patch.u0 = u0;
  patch.v0 = v0;
  patch.side = side;
  patch.cells = 1;
  patch.bits = {0};
  return patch;
}

}  // namespace

Quad PrintedBoardQuad(const CalibrationBoard& board, double margin_m) {
  const Eigen::Vector2d lo = board.PatternMin(), hi = board.PatternMax();
  Quad q;
  q.size_u = hi.x() - lo.x() + 2 * margin_m;
  q.size_v = hi.y() - lo.y() + 2 * margin_m;
  q.texture.albedo = 0.9f;
  q.texture.white = 0.9f;
  q.texture.dark = 0.05f;
  q.body = "board";
  const bool y_up = board.kind() == BoardKind::kAprilGrid;  // Kalibr's frame
  q.axis_u = Eigen::Vector3d::UnitX();
  q.axis_v = Eigen::Vector3d(0.0, y_up ? -1.0 : 1.0, 0.0);
  q.origin = Eigen::Vector3d(lo.x() - margin_m, y_up ? hi.y() + margin_m : lo.y() - margin_m, 0);
  // Texture coordinates of a board point (x, y).
  const auto u_of = [&](double x) { return x - q.origin.x(); };
  const auto v_of = [&](double y) { return y_up ? q.origin.y() - y : y - q.origin.y(); };
  if (const Chessboard* c = board.chessboard()) {
    q.texture.boards.push_back({c->cols, c->rows, c->square_m, margin_m, margin_m, false});
  } else if (const CharucoBoard* c = board.charuco()) {
    q.texture.boards.push_back(
        {c->cols - 1, c->rows - 1, c->square_m, margin_m, margin_m, !c->IsBlack(0, 0)});
    for (int id = 0; id < c->NumMarkers(); ++id) {
      const Eigen::Vector3d tl = c->MarkerCorners(id)[0];
      q.texture.markers.push_back(
          MakeMarkerPatch(c->dictionary, id, u_of(tl.x()), v_of(tl.y()), c->marker_m, 0.0));
    }
  } else {
    const AprilGrid& g = *board.aprilgrid();
    const double s = g.spacing * g.tag_m;
    for (int tag = 0; tag < g.NumTags(); ++tag) {
      // The tag's top-left corner as printed is its corner (0, 1).
      const Eigen::Vector3d tl = g.CornerInBoard(g.TagCornerIds(tag)[0]);
      q.texture.markers.push_back(AprilTagPatch(g, tag, u_of(tl.x()), v_of(tl.y())));
    }
    for (int y = 0; y <= g.rows; ++y) {
      for (int x = 0; x <= g.cols; ++x) {
        // The squares in the gaps, between the corners of up to four tags.
        q.texture.markers.push_back(
            DarkSquare(u_of(x * g.Pitch() - s), v_of(y * g.Pitch()), s));
      }
    }
  }
  return q;
}

BoardProxy ChessboardProxy(const CalibrationBoard& board) {
  if (const Chessboard* c = board.chessboard()) return {*c, Rigid3d()};
  const Eigen::Vector2d lo = board.PatternMin(), hi = board.PatternMax();
  int squares_x = 0, squares_y = 0;
  Eigen::Matrix3d proxy_from_board_rotation = Eigen::Matrix3d::Identity();
  if (const CharucoBoard* c = board.charuco()) {
    squares_x = c->cols;
    squares_y = c->rows;
  } else {
    squares_x = std::max(2, board.aprilgrid()->cols);
    squares_y = std::max(2, board.aprilgrid()->rows);
    proxy_from_board_rotation.diagonal() << 1, -1, -1;  // y up, z out -> y down, z in
  }
  const double square =
      std::max((hi.x() - lo.x()) / squares_x, (hi.y() - lo.y()) / squares_y);
  BoardProxy proxy;
  proxy.chessboard = Chessboard{squares_x - 1, squares_y - 1, square};
  const Eigen::Vector3d proxy_centre(square * (squares_x / 2.0 - 1),
                                     square * (squares_y / 2.0 - 1), 0.0);
  const Eigen::Vector3d board_centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0);
  proxy.proxy_from_board = Rigid3d(proxy_from_board_rotation,
                                   proxy_centre - proxy_from_board_rotation * board_centre);
  return proxy;
}

Scene MakeBoardScene(const CalibrationBoard& board, double margin_m,
                     const Rigid3d& cam_from_board) {
  CalibViewsOptions options;
  options.board = ChessboardProxy(board).chessboard;
  Scene scene = MakeCalibScene(options, Rigid3d());
  for (Quad& quad : scene.quads) {
    if (quad.body == "board") quad = PrintedBoardQuad(board, margin_m).Transformed(cam_from_board);
  }
  return scene;
}

}  // namespace hoikit
