// The box itself: marker panels, the rear panel with its opening, the room outside,
// the LEDs, and the four cameras with their housings.
#include <cmath>

#include "hoikit/core/random.h"
#include "hoikit/geometry/look_at.h"
#include "hoikit/sim/aruco_pattern.h"
#include "hoikit/sim/box_world.h"

namespace hoikit {
namespace {

// A square panel of side `size` centred at `centre`, front facing `inward`, with v
// "down": -z for walls, -y for the floor and ceiling.
Quad PanelQuad(const Eigen::Vector3d& centre, const Eigen::Vector3d& inward,
               double size_u, double size_v) {
  const Eigen::Vector3d v = std::abs(inward.z()) > 0.5
                                ? Eigen::Vector3d(-Eigen::Vector3d::UnitY())
                                : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
  Quad q;
  q.axis_v = v;
  q.axis_u = inward.cross(v);
  q.size_u = size_u;
  q.size_v = size_v;
  q.origin = centre - q.axis_u * size_u / 2 - q.axis_v * size_v / 2;
  return q;
}

struct PanelDef {
  const char* name;
  Eigen::Vector3d inward;  // unit normal into the box
  int first_id;
};

const PanelDef kPanels[] = {
    {"front", Eigen::Vector3d(0, 1, 0), 0},   {"left", Eigen::Vector3d(1, 0, 0), 16},
    {"right", Eigen::Vector3d(-1, 0, 0), 32}, {"top", Eigen::Vector3d(0, 0, -1), 48},
    {"bottom", Eigen::Vector3d(0, 0, 1), 64},
};

}  // namespace

Marker MarkerOnQuad(const Quad& quad, const MarkerPatch& patch, const std::string& part) {
  Marker m;
  m.id = patch.id;
  m.part = part;
  const double s = patch.side;
  m.corners_in_body = {quad.Point(patch.u0, patch.v0), quad.Point(patch.u0 + s, patch.v0),
                       quad.Point(patch.u0 + s, patch.v0 + s),
                       quad.Point(patch.u0, patch.v0 + s)};
  return m;
}

void AddBoxPanels(const BoxWorldOptions& options, BoxWorld* world) {
  const double half = options.box_size_m / 2;
  const double pitch = options.box_size_m / 4;
  const double side = options.panel_marker_side_m;
  // The markers are printed on one sheet covering each panel (matte white paper): a
  // darker panel around small paper squares would give the
  // detector a second, outer square contour next to each marker's border.
  Texture sheet;
  sheet.albedo = 0.86f;
  Texture plywood;
  plywood.albedo = 0.55f;
  plywood.grain = 0.06f;
  for (const PanelDef& panel : kPanels) {
    Quad q = PanelQuad(-half * panel.inward, panel.inward, options.box_size_m,
                       options.box_size_m);
    q.texture = sheet;
    q.body = "box";
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        const double offset = (pitch - side) / 2;
        // The quiet zone (white around the black border) is the whole sheet.
        q.texture.markers.push_back(
            MakeMarkerPatch(options.dictionary, panel.first_id + 4 * r + c,
                            c * pitch + offset, r * pitch + offset, side, 0.01));
      }
    }
    for (const MarkerPatch& patch : q.texture.markers) {
      world->box_markers.Add(MarkerOnQuad(q, patch, ""));
    }
    world->static_scene.quads.push_back(q);
  }

  // Rear panel (y = +half, facing -y) with a square opening for the forearm.
  const Eigen::Vector3d rear_in(0, -1, 0);
  const double hole = 0.16;
  const double strip = (options.box_size_m - hole) / 2;
  auto rear_piece = [&](double cx, double cz, double su, double sv) {
    Quad q = PanelQuad(Eigen::Vector3d(cx, half, cz), rear_in, su, sv);
    q.texture = plywood;
    q.body = "box";
    world->static_scene.quads.push_back(q);
  };
  rear_piece(0, half - strip / 2, options.box_size_m, strip);   // above the opening
  rear_piece(0, -half + strip / 2, options.box_size_m, strip);  // below
  rear_piece(-half + strip / 2, 0, strip, hole);                // left of it
  rear_piece(half - strip / 2, 0, strip, hole);                 // right of it
  // The room behind the opening: a dim wall.
  Quad wall = PanelQuad(Eigen::Vector3d(0, half + 0.8, 0), rear_in, 4.0, 4.0);
  wall.texture.albedo = 0.18f;
  wall.texture.grain = 0.2f;
  wall.body = "room";
  world->static_scene.quads.push_back(wall);

  // LEDs on the panels (seed 004 §4.1), deliberately unequal: lighting is uneven.
  world->static_scene.ambient = 0.55;
  world->static_scene.lights = {
      {Eigen::Vector3d(-0.18, -0.2, 0.22), 0.012},
      {Eigen::Vector3d(0.2, 0.15, 0.22), 0.009},
      {Eigen::Vector3d(0.0, -0.23, -0.18), 0.007},
      {Eigen::Vector3d(0.22, -0.1, -0.2), 0.005},
  };
}

void AddCameras(const BoxWorldOptions& options, BoxWorld* world) {
  const double half = options.box_size_m / 2;
  struct Mount {
    const char* name;
    Eigen::Vector3d inward;  // of the panel it is fixed to
    Eigen::Vector3d down;    // image "down" direction in the box frame
  };
  const Mount mounts[] = {
      {"left", Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, -1)},
      {"right", Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, -1)},
      {"top", Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, -1, 0)},
      {"front", Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1)},
  };
  Rng rng(options.seed, 2000);
  Texture housing;
  housing.albedo = 0.08f;
  int index = 0;
  for (const Mount& mount : mounts) {
    // 25 mm in front of the panel (lens housing), a few mm of mounting tolerance, and
    // aimed at the box centre within about a degree.
    const Eigen::Vector3d jitter(rng.Uniform(-0.004, 0.004), rng.Uniform(-0.004, 0.004),
                                 rng.Uniform(-0.004, 0.004));
    const Eigen::Vector3d position = -half * mount.inward + 0.025 * mount.inward +
                                     (jitter - jitter.dot(mount.inward) * mount.inward);
    const Eigen::Vector3d target(rng.Uniform(-0.006, 0.006), rng.Uniform(-0.006, 0.006),
                                 rng.Uniform(-0.006, 0.006));
    Eigen::Matrix3d box_from_cam_r =
        WorldFromCamRotationLookingAt(position, target, -mount.down);
    const double roll = rng.Uniform(-0.015, 0.015);
    box_from_cam_r = box_from_cam_r * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
    const Rigid3d box_from_cam(box_from_cam_r, position);

    RigCamera camera;
    camera.name = mount.name;
    camera.camera = MakeWideCamera(options.lens, options.seed, index);
    camera.cam_from_rig = box_from_cam.Inverse();
    world->rig.cameras.push_back(camera);
    world->camera_bodies.push_back(box_from_cam);
    // Housing: 30 x 30 mm, from just behind the lens back to the panel.
    const Rigid3d box_from_housing =
        box_from_cam *
        Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -0.013));
    AddCuboid(box_from_housing, Eigen::Vector3d(0.03, 0.03, 0.024), housing,
              std::string("camera_") + mount.name, &world->static_scene);
    ++index;
  }
}

}  // namespace hoikit
