// The modular object and the hand-shaped gripper: marker layout on the object and on
// the fingertips, the grasp, and the gripper's body (palm, finger links, forearm).
#include <cmath>

#include "hoikit/sim/aruco_pattern.h"
#include "hoikit/sim/box_world.h"

namespace hoikit {
namespace {

constexpr int kObjectFirstId = 100;     // 2 per face: 100-111
constexpr int kFingertipFirstId = 120;  // 4 per fingertip: 120-135

// Hand frame (at rotation 0 it is the box frame): the palm behind the object (+y).
constexpr double kPalmFrontY = 0.035;  // metres

Texture PrintedPlastic(float albedo) {
  Texture t;
  t.albedo = albedo;
  t.white = 0.9f;
  t.dark = 0.05f;
  return t;
}

// Two markers along the longer side of a face of size (su, sv).
void AddTwoMarkers(const BoxWorldOptions& options, int first_id, Quad* face) {
  const bool along_u = face->size_u >= face->size_v;
  const double longer = along_u ? face->size_u : face->size_v;
  const double shorter = along_u ? face->size_v : face->size_u;
  const double side =
      std::min({options.object_marker_side_m, 0.8 * shorter, 0.42 * longer});
  for (int j = 0; j < 2; ++j) {
    const double c_long = longer * (j == 0 ? 0.25 : 0.75);
    const double c_short = shorter / 2;
    const double cu = along_u ? c_long : c_short, cv = along_u ? c_short : c_long;
    face->texture.markers.push_back(MakeMarkerPatch(
        options.dictionary, first_id + j, cu - side / 2, cv - side / 2, side, 0.0015));
  }
}

Eigen::Matrix3d FingerRotation(const Eigen::Vector3d& into_object, double yaw) {
  const Eigen::Vector3d z = into_object.normalized();
  const Eigen::Vector3d y =
      (Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(z) * z)
          .normalized();  // towards the palm
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d r;
  r << x, y, z;
  return r * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

void AddObjectAndFingers(const BoxWorldOptions& options, BoxWorld* world) {
  world->object = MakeModularObject(options.object, options.seed);
  const Eigen::Vector3d dims = options.object.dims;
  for (int face = 0; face < 6; ++face) {
    Quad q = CuboidFace(dims, face);
    q.texture = PrintedPlastic(0.85f);  // white PLA: quiet zone around the markers
    q.body = "object";
    AddTwoMarkers(options, kObjectFirstId + 2 * face, &q);
    for (const MarkerPatch& patch : q.texture.markers) {
      world->object_markers.Add(MarkerOnQuad(q, patch, ""));
    }
    world->object_quads.push_back(q);
  }
  // The object sits a few millimetres off the pronation axis and slightly tilted in
  // the hand, as a real grasp would be.
  world->hand_from_object = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(
                                        0.012, Eigen::Vector3d(1, 2, 0.5).normalized())),
                                    Eigen::Vector3d(0.003, -0.02, 0.004));

  // Contacts: thumb on -z opposing the middle finger; index, middle, pinky on +z.
  const double s = options.fingertip_side_m;
  const struct {
    Eigen::Vector3d contact_in_object;
    Eigen::Vector3d into_object;
    double yaw;  // radians about the sensor normal, for a less regular hand
  } layout[4] = {
      {Eigen::Vector3d(0.0, 0.0, -dims.z() / 2), Eigen::Vector3d(0, 0, 1), 0.0},
      {Eigen::Vector3d(0.034, 0.002, dims.z() / 2), Eigen::Vector3d(0, 0, -1), 0.07},
      {Eigen::Vector3d(0.0, -0.001, dims.z() / 2), Eigen::Vector3d(0, 0, -1), -0.03},
      {Eigen::Vector3d(-0.034, 0.003, dims.z() / 2), Eigen::Vector3d(0, 0, -1), -0.1},
  };
  const int marker_faces[4] = {0, 1, 3, 5};  // +x, -x, -y (tip), -z (outer)
  for (int f = 0; f < 4; ++f) {
    FingerGeometry& finger = world->fingers[f];
    const Eigen::Matrix3d r = FingerRotation(layout[f].into_object, layout[f].yaw);
    // The cube's contact face is pad_m away from the object; the pad fills the gap.
    const Eigen::Vector3d centre =
        layout[f].contact_in_object - r.col(2) * (options.pad_m + s / 2);
    finger.object_from_finger_nominal = Rigid3d(r, centre);
    finger.contact_in_finger = Eigen::Vector3d(0, 0, s / 2 + options.pad_m);
    int j = 0;
    for (int face = 0; face < 6; ++face) {
      Quad q = CuboidFace(Eigen::Vector3d(s, s, s), face);
      q.texture = PrintedPlastic(0.85f);
      q.body = kFingerNames[f];
      if (j < 4 && face == marker_faces[j]) {
        const double side = options.fingertip_marker_side_m;
        q.texture.markers.push_back(
            MakeMarkerPatch(options.dictionary, kFingertipFirstId + 4 * f + j,
                            (q.size_u - side) / 2, (q.size_v - side) / 2, side, 0.0008));
        world->fingertip_markers.Add(
            MarkerOnQuad(q, q.texture.markers.back(), kFingerNames[f]));
        ++j;
      }
      world->finger_quads[f].push_back(q);
    }
    // The silicone pad over the sensor, between the cube and the object.
    Scene pad;
    AddCuboid(Rigid3d(Eigen::Quaterniond::Identity(),
                      Eigen::Vector3d(0, 0, s / 2 + options.pad_m / 2)),
              Eigen::Vector3d(0.8 * s, 0.8 * s, options.pad_m), PrintedPlastic(0.2f),
              kFingerNames[f], &pad);
    for (Quad& q : pad.quads) world->finger_quads[f].push_back(q);
  }
}

void AddGripperBody(const BoxWorld& world, int step, Scene* scene) {
  const Rigid3d& box_from_hand = world.box_from_hand[step];
  const Texture body = PrintedPlastic(0.3f);
  // Palm and forearm, along the pronation axis (hand y) through the rear opening.
  AddCuboid(box_from_hand * Rigid3d(Eigen::Quaterniond::Identity(),
                                    Eigen::Vector3d(0, kPalmFrontY + 0.015, 0)),
            Eigen::Vector3d(0.12, 0.03, 0.11), body, "gripper", scene);
  AddCuboid(box_from_hand * Rigid3d(Eigen::Quaterniond::Identity(),
                                    Eigen::Vector3d(0, kPalmFrontY + 0.03 + 0.35, 0)),
            Eigen::Vector3d(0.07, 0.7, 0.07), body, "gripper", scene,
            {false, false, true});
  // One link per finger from the fingertip's palm-side face to the palm.
  const double s = world.options.fingertip_side_m;
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d attach =
        world.hand_from_object *
        (world.object_from_finger[step][f] * Eigen::Vector3d(0, s / 2, 0));
    const double length = kPalmFrontY - attach.y();
    if (length <= 0) continue;
    const Eigen::Vector3d centre(attach.x(), attach.y() + length / 2, attach.z());
    AddCuboid(box_from_hand * Rigid3d(Eigen::Quaterniond::Identity(), centre),
              Eigen::Vector3d(0.012, length, 0.01), body, "gripper", scene,
              {false, false, true, true, false, false});
  }
}

}  // namespace hoikit
