#include "hoikit/sim/box_world.h"

#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/sim/aruco_pattern.h"
#include "hoikit/core/random.h"

namespace hoikit {

void BoxWorldOptions::Check() const {
  HOIKIT_CHECK_OPTION(BoxWorldOptions, steps, steps >= 1 && steps <= 3600);
  HOIKIT_CHECK_OPTION(BoxWorldOptions, box_size_m, box_size_m >= 0.3 && box_size_m <= 2);
  HOIKIT_CHECK_OPTION(BoxWorldOptions, panel_marker_side_m,
                      panel_marker_side_m > 0 && panel_marker_side_m < box_size_m / 4);
  HOIKIT_CHECK_OPTION(BoxWorldOptions, thumb_shift_m, thumb_shift_m >= 0);
  HOIKIT_CHECK_OPTION(BoxWorldOptions, thumb_twist_rad, thumb_twist_rad >= 0);
  lens.Check();
  object.Check();
  forces.Check();
  // Ids 0-135 must exist in the dictionary.
  if (DictionarySize(dictionary) < 136) {
    ThrowUsage("dictionary " + dictionary + " has fewer than the 136 ids the box uses",
               "use DICT_4X4_250 or larger");
  }
}

BoxWorld MakeBoxWorld(const BoxWorldOptions& options) {
  options.Check();
  BoxWorld world;
  world.options = options;
  AddCameras(options, &world);
  AddBoxPanels(options, &world);
  AddObjectAndFingers(options, &world);

  Rng spring(options.seed, 500);
  Rng sensors(options.seed, 600);
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // pronation axis, box frame
  for (int k = 0; k < options.steps; ++k) {
    const double angle = 2 * std::numbers::pi * k / options.steps;
    world.rotation_rad.push_back(angle);
    world.box_from_hand.push_back(Rigid3d(
        Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)), Eigen::Vector3d::Zero()));
    world.box_from_object.push_back(world.box_from_hand.back() * world.hand_from_object);

    std::array<Rigid3d, 4> fingers;
    for (int f = 0; f < 4; ++f) fingers[f] = world.fingers[f].object_from_finger_nominal;
    // The thumb's spring: it slides and twists a little on its face (finger frame
    // x, y and rotation about z, the sensor normal), keeping contact.
    const Eigen::Vector3d shift(options.thumb_shift_m * spring.Normal(),
                                options.thumb_shift_m * spring.Normal(), 0.0);
    const double twist = options.thumb_twist_rad * spring.Normal();
    fingers[0] =
        fingers[0] *
        Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitZ())),
                shift);
    world.object_from_finger.push_back(fingers);

    std::vector<Contact> contacts;
    for (int f = 0; f < 4; ++f) {
      Contact c;
      c.finger = kFingerNames[f];
      c.point_in_object = fingers[f] * world.fingers[f].contact_in_finger;
      c.normal_in_object = fingers[f].RotationMatrix().col(2);
      contacts.push_back(c);
    }
    const Eigen::Vector3d gravity_in_object =
        world.box_from_object.back().RotationMatrix().transpose() *
        Eigen::Vector3d(0, 0, -1);
    world.forces.push_back(SolveGraspForces(contacts, world.object.mass,
                                            gravity_in_object, options.forces, &sensors));
    world.contacts.push_back(std::move(contacts));
  }
  return world;
}

Scene BoxWorld::SceneAtStep(int step) const {
  Scene scene = static_scene;
  const Rigid3d& box_from_obj = box_from_object[step];
  for (const Quad& q : object_quads) scene.quads.push_back(q.Transformed(box_from_obj));
  for (int f = 0; f < 4; ++f) {
    const Rigid3d box_from_finger = box_from_obj * object_from_finger[step][f];
    for (const Quad& q : finger_quads[f]) {
      scene.quads.push_back(q.Transformed(box_from_finger));
    }
  }
  AddGripperBody(*this, step, &scene);
  return scene;
}

}  // namespace hoikit
