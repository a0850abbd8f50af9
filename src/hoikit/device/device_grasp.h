// The fingertip forces of the box world's grasp with the gripper at any angle: what
// `hoikit device-sim`'s force sensors feel (seed 004 §4.3).
//
// The gripper turns about the pronation axis (the box's y axis, as in sim/box_world.h);
// at angle theta the object's attitude is R_y(theta) * hand_from_object and gravity
// in the object frame follows from it exactly. The contacts are those of the box
// world's step nearest to theta (the thumb's spring shifts it a little from step to
// step), so at the angle of step k the true forces are exactly the box world's
// forces[k].normal_n, which is the ground truth an acquisition against the
// simulator is compared with. The grasp is quasi-static: the gripper's motion adds
// no inertial force. (A centre of mass r metres off the axis accelerates by alpha r,
// alpha = ACCEL * 2 pi / steps_per_rev: 2.9 rad/s^2 at 1500 steps/s^2 on 3200 steps
// per revolution, so under 1 % of g for r <= 3 cm.)
#pragma once

#include "hoikit/core/random.h"
#include "hoikit/sim/box_world.h"
#include "hoikit/sim/grasp_forces.h"

namespace hoikit {

// The box world's step whose angle is nearest to `angle_rad` (any real; wrapped).
int NearestWorldStep(const BoxWorld& world, double angle_rad);

// The grasp forces at `angle_rad` (radians about the pronation axis, 0 = step 0).
// `options` carries the sensors' noise and range (normally world.options.forces);
// `rng` draws the noise of reading_n.
GraspForces GraspForcesAtAngle(const BoxWorld& world, double angle_rad,
                               const GraspForceOptions& options, Rng* rng);

}  // namespace hoikit
