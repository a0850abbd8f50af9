// A scene for the synthetic renderer: planar textured rectangles ("quads") in one
// world frame. Every surface of the synthetic worlds (box panels, object faces,
// fingertip faces, gripper links, calibration board) is a quad whose texture is
// analytic (solid, ArUco markers, chessboard), so edges are exact at any resolution
// and the true image position of every marker or board corner is known.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// One printed square marker on a texture: its top-left corner at (u0, v0) in the
// texture's metric coordinates and its side, with the cell pattern of the ArUco
// dictionary (6x6 cells for 4x4 bits and a one-cell black border).
struct MarkerPatch {
  int id = -1;
  double u0 = 0.0, v0 = 0.0;       // metres, texture coordinates of the top-left corner
  double side = 0.0;               // metres, outer side of the black border
  int cells = 6;                   // cells per side, including the border
  std::vector<std::uint8_t> bits;  // cells*cells, row-major from the top, 1 = white
  // White paper around the marker (quiet zone), metres on each side.
  double margin = 0.0;
};

// A chessboard printed on a texture: (cols + 1) x (rows + 1) squares whose first
// square (dark) has its top-left corner at (u0, v0). Inner corner (r, c) is at
// (u0 + (c + 1) * square, v0 + (r + 1) * square).
struct BoardPatch {
  int cols = 0, rows = 0;  // inner corners
  double square = 0.0;     // metres
  double u0 = 0.0, v0 = 0.0;
  bool first_white = false;  // the first square white (a legacy ChArUco board)
};

// Reflectance of a quad's surface as a function of metric texture coordinates (u to
// the right, v down, as seen facing the quad's front). Values are albedos in [0, 1].
struct Texture {
  float albedo = 0.5f;  // background
  float dark = 0.05f;   // black ink of markers and board squares
  float white = 0.9f;   // white paper of markers and board
  std::vector<MarkerPatch> markers;
  std::vector<BoardPatch> boards;
  // Mild large-scale variation of the background (wood grain, print density): the
  // albedo is multiplied by 1 + grain * sin(...) in u and v; 0 disables it.
  float grain = 0.0f;

  float Sample(double u, double v) const;
};

// A rectangle: corner `origin` and the unit axes `axis_u` (right) and `axis_v` (down)
// as seen facing its front, sizes in metres. The front normal is axis_v x axis_u
// (towards the viewer who sees u to the right and v down).
struct Quad {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();
  double size_u = 0.0, size_v = 0.0;  // metres
  Texture texture;
  std::string body;  // what it belongs to ("box", "object", "thumb", "board", ...)

  Eigen::Vector3d Normal() const { return axis_v.cross(axis_u); }
  Eigen::Vector3d Point(double u, double v) const {
    return origin + u * axis_u + v * axis_v;
  }
  // The quad with every point mapped by `target_from_source`.
  Quad Transformed(const Rigid3d& target_from_source) const;
};

// A point light: irradiance falls with distance squared and the cosine of incidence.
struct PointLight {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, metres
  double power = 1.0;  // irradiance at 1 m, in units of the ambient term
};

struct Scene {
  std::vector<Quad> quads;
  std::vector<PointLight> lights;
  double ambient = 0.5;  // irradiance independent of position and orientation
  // The LEDs sit behind diffusers: closer than this (metres) their irradiance stops
  // growing, so a surface next to a light is bright but not a singular hot spot.
  double light_min_distance = 0.15;

  // Irradiance at a point with unit normal `normal` (either side lit), world frame.
  double Irradiance(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const;
};

// Adds the six faces of a cuboid of size `dims` (metres) centred on the origin of the
// frame `world_from_cuboid`, all with `texture`, outward front normals.
// Face order: +x, -x, +y, -y, +z, -z. `skip` (same order) leaves faces out.
void AddCuboid(const Rigid3d& world_from_cuboid, const Eigen::Vector3d& dims,
               const Texture& texture, const std::string& body, Scene* scene,
               std::array<bool, 6> skip = {});

// The quad of face `face` (order of AddCuboid) of a cuboid in its own frame, with u
// and v chosen so that v points "down" along -z for the side faces, and along +y
// (for +z) / -y (for -z) on the top and bottom faces.
Quad CuboidFace(const Eigen::Vector3d& dims, int face);

}  // namespace hoikit
