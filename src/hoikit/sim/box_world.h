// The acquisition box of seed 004 §4 as a synthetic world with exact ground truth.
//
// Box frame: origin at the centre of the box interior, x to the right and z up as seen
// by the front camera, y from the front panel towards the rear opening (right-handed).
// Five inner panels (front, left, right, top, bottom) carry a 4x4 grid of ArUco
// markers each, ids in one block of 16 per panel (front 0-15, left 16-31, right
// 32-47, top 48-63, bottom 64-79, as seed 004 Fig. 4.2 gives 64-79 to the bottom),
// numbered row by row from the top-left as seen facing the panel. The rear panel has
// the opening through which the gripper's forearm enters along the pronation axis
// (the box's y axis). Four cameras at the centres of the left, right, top and front
// panels look at the box centre.
//
// The gripper (hand frame = box frame at rotation 0) holds the modular object between
// the spring-loaded thumb (on the object's -z face) and the index, middle and pinky
// fingertips (on its +z face). Step k rotates hand and object by k * 360 deg / steps
// about the pronation axis; the three fingers are rigid on the object, the thumb
// shifts slightly on its face from step to step (its spring).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/sim/grasp_forces.h"
#include "hoikit/sim/mass_model.h"
#include "hoikit/sim/scene.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {

struct BoxWorldOptions {
  std::uint64_t seed = 1;
  int steps = 20;          // rotation steps over 360 degrees
  WideCameraOptions lens;  // image size and lens of the four cameras
  std::string dictionary = "DICT_4X4_250";
  double box_size_m = 0.5;                 // inner side of the (cubic) box
  double panel_marker_side_m = 0.09;       // 4x4 per panel on a 0.125 m pitch
  double object_marker_side_m = 0.035;     // on the object's long faces
  double fingertip_side_m = 0.02;          // cube-like fingertips
  double fingertip_marker_side_m = 0.014;  // 3 mm of white face around it
  double pad_m = 0.002;                    // silicone over each sensor (seed 004 §4.3)
  // Thumb spring: per step, in-plane shift (metres) and rotation about the contact
  // normal (radians), standard deviations.
  double thumb_shift_m = 0.0005;
  double thumb_twist_rad = 0.015;
  ModularObjectOptions object;
  GraspForceOptions forces;

  void Check() const;
};

// The four fingers in the order of every per-finger table.
inline const std::array<std::string, 4> kFingerNames = {"thumb", "index", "middle",
                                                        "pinky"};

struct FingerGeometry {
  // Fingertip frame: origin at the cube's centre, z towards the object (the sensor's
  // normal), y towards the palm (where the link attaches), x = y cross z.
  Rigid3d object_from_finger_nominal;
  Eigen::Vector3d contact_in_finger = Eigen::Vector3d::Zero();  // sensor pad surface
};

struct BoxWorld {
  BoxWorldOptions options;
  Rig rig;                             // cam_from_rig = cam_from_box
  std::vector<Rigid3d> camera_bodies;  // box_from_cam of each camera's housing
  MarkerMap box_markers, object_markers, fingertip_markers;  // body frames
  ModularObject object;
  std::array<FingerGeometry, 4> fingers;
  Rigid3d hand_from_object;

  // Per step.
  std::vector<double> rotation_rad;  // about the pronation axis
  std::vector<Rigid3d> box_from_hand;
  std::vector<Rigid3d> box_from_object;
  std::vector<std::array<Rigid3d, 4>> object_from_finger;
  std::vector<std::vector<Contact>> contacts;  // thumb, index, middle, pinky
  std::vector<GraspForces> forces;

  Scene static_scene;  // panels, camera housings, rear wall, outside, lights (box frame)
  std::array<std::vector<Quad>, 4> finger_quads;  // each fingertip in its own frame
  std::vector<Quad> object_quads;                 // object frame

  // Everything at `step`, box frame: the static scene, the object, the fingertips and
  // the gripper's body (palm, links, forearm).
  Scene SceneAtStep(int step) const;
};

BoxWorld MakeBoxWorld(const BoxWorldOptions& options);

// Pieces of MakeBoxWorld (box_panels.cc, gripper.cc).
void AddBoxPanels(const BoxWorldOptions& options, BoxWorld* world);
void AddCameras(const BoxWorldOptions& options, BoxWorld* world);
void AddObjectAndFingers(const BoxWorldOptions& options, BoxWorld* world);
void AddGripperBody(const BoxWorld& world, int step, Scene* scene);

// The marker map entry of `patch` printed on `quad` (body frame), ArUco corner order.
Marker MarkerOnQuad(const Quad& quad, const MarkerPatch& patch, const std::string& part);

}  // namespace hoikit
