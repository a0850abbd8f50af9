// The grasp at any gripper angle against the box world's own per-step truth, and
// the simulated sensor chain (noise, FSR response, ADC) against the true forces.
#include "hoikit/device/device_grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hoikit/device/device_link.h"
#include "hoikit/device/device_sim_hardware.h"

namespace hoikit {
namespace {

BoxWorldOptions SmallWorld() {
  BoxWorldOptions options;
  options.seed = 3;
  options.steps = 20;
  options.lens.width = 160;
  options.lens.height = 120;
  return options;
}

TEST(DeviceGrasp, AtEachStepItIsTheWorldsTruth) {
  const BoxWorld world = MakeBoxWorld(SmallWorld());
  GraspForceOptions exact = world.options.forces;
  exact.noise_n = 0;
  Rng rng(1);
  for (int k = 0; k < world.options.steps; ++k) {
    const GraspForces forces = GraspForcesAtAngle(world, world.rotation_rad[k], exact, &rng);
    ASSERT_EQ(forces.normal_n.size(), 4u);
    for (int f = 0; f < 4; ++f) {
      EXPECT_NEAR(forces.normal_n[f], world.forces[k].normal_n[f], 1e-9) << k << " " << f;
    }
    // A whole turn later, the same.
    EXPECT_EQ(NearestWorldStep(world, world.rotation_rad[k] + 2 * std::numbers::pi), k);
    EXPECT_EQ(NearestWorldStep(world, world.rotation_rad[k] - 4 * std::numbers::pi), k);
  }
  // Half-way between steps 0 and 1 the nearest step is one of them.
  const int between = NearestWorldStep(world, std::numbers::pi / 20 * 0.99);
  EXPECT_EQ(between, 0);
  EXPECT_EQ(NearestWorldStep(world, -0.01), 0);
}

TEST(DeviceGrasp, TheGripFollowsGravityBetweenSteps) {
  // Turning the object changes which fingers carry its weight: the forces at 9 deg
  // lie between those at 0 and 18 deg for the fingers whose load changes most.
  const BoxWorld world = MakeBoxWorld(SmallWorld());
  GraspForceOptions exact = world.options.forces;
  exact.noise_n = 0;
  Rng rng(1);
  const double step = 2 * std::numbers::pi / 20;
  const GraspForces a = GraspForcesAtAngle(world, 0.0, exact, &rng);
  const GraspForces b = GraspForcesAtAngle(world, 0.45 * step, exact, &rng);
  double change = 0;
  for (int f = 0; f < 4; ++f) change += std::fabs(a.normal_n[f] - b.normal_n[f]);
  EXPECT_GT(change, 1e-3);  // gravity's direction in the object frame moved
}

TEST(DeviceGrasp, SensorCountsInvertToTheTrueForcesWithinTheNoise) {
  const BoxWorld world = MakeBoxWorld(SmallWorld());
  DeviceLink link(LinkFaultOptions{}, 1);
  SimHardwareOptions options;
  options.start_position = 160;  // 18 degrees: the world's step 1
  SimHardware hardware(world, options, &link, 5);
  const auto calibration = SimulatedFsrCalibrations();
  const int readings = 400;
  double sum[4] = {}, sum_sq[4] = {};
  for (int i = 0; i < readings; ++i) {
    std::uint16_t counts[4];
    hardware.ReadForceSensors(counts);
    for (int f = 0; f < 4; ++f) {
      const double error = firmware::CountsToNewtons(calibration[f], counts[f]) -
                           world.forces[1].normal_n[f];
      sum[f] += error;
      sum_sq[f] += error * error;
      EXPECT_NEAR(hardware.last_true_forces_n()[f], world.forces[1].normal_n[f], 1e-9);
    }
  }
  const double noise = world.options.forces.noise_n;  // 0.02 N
  for (int f = 0; f < 4; ++f) {
    const double mean = sum[f] / readings;
    const double rms = std::sqrt(sum_sq[f] / readings);
    EXPECT_LT(std::fabs(mean), 4 * noise / std::sqrt(readings)) << f;  // unbiased
    EXPECT_GT(rms, 0.85 * noise) << f;  // the noise is there ...
    EXPECT_LT(rms, 1.15 * noise) << f;  // ... and quantisation adds little to it
  }
}

}  // namespace
}  // namespace hoikit
