// The physics check stage (`hoikit physics SESSION`): force-pose consistency and the
// mass and centre of mass from the fingertip forces alone (seed 004 §2.1, §4.3).
//
// From the session it reads session.yaml (the fingertips), capture/forces.csv (the
// normal-force readings per step) and, per step, the object's pose and every
// fingertip's contact point and normal: the tracked ones (results/object_poses.yaml,
// results/contacts.csv, written by `hoikit track`) or, with use_truth, the simulator's
// (ground_truth/object_poses.yaml, ground_truth/contact_forces.csv). Gravity points
// along the box frame's -z (the box's z axis is up, sim/box_world.h).
//   - equilibrium: each step's residual and needed friction given mass properties
//     (physics/equilibrium_check.h): the object's configuration (SESSION/object.yaml,
//     or `object`) or else ground_truth/mass_properties.yaml; skipped without either.
//   - estimate: mass and CoM from the readings alone (physics/com_from_forces.h), with
//     the errors against ground_truth/mass_properties.yaml when the session has one.
// A step without an object pose or without a contact of every fingertip is left out
// and listed. The stage writes nothing.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/physics/com_from_forces.h"
#include "hoikit/physics/equilibrium_check.h"
#include "hoikit/physics/mass_properties.h"

namespace hoikit {

struct PhysicsStageOptions {
  bool use_truth = false;  // ground-truth poses and contacts instead of results/
  // Mass properties for the equilibrium check: a configuration (YAML, docs/physics.md)
  // or a mass-properties file (mass_kg, com_in_object, inertia_about_com); empty:
  // SESSION/object.yaml, else SESSION/ground_truth/mass_properties.yaml.
  std::filesystem::path object;
  double gravity_m_s2 = 9.80665;  // along the box frame's -z
  EquilibriumOptions equilibrium;
  ComFromForcesOptions estimate;

  void Check() const;
};

struct PhysicsStageSummary {
  std::filesystem::path session;
  std::string poses;  // "results" or "ground_truth"
  std::vector<int> used_steps, skipped_steps;
  std::filesystem::path reference_file;     // the check's mass properties, or empty
  std::optional<MassProperties> reference;  // read from it
  EquilibriumCheck equilibrium;             // no steps without a reference
  ComFromForces estimate;
  std::optional<MassProperties> truth;  // ground_truth/mass_properties.yaml, if any
  double seconds = 0.0;

  // "Physics of SESSION (results poses, 20 steps): equilibrium 0 of 20 steps
  // inconsistent (largest residual 2.3 sigma, friction up to 0.40); from the forces
  // mass 132.8 +- 1.3 g, CoM along -1.94 +- 0.24 mm; across, height not identifiable."
  std::string BriefReport() const;
};

// Errors (kBadInput) name the missing or malformed file.
PhysicsStageSummary CheckSessionPhysics(const std::filesystem::path& session,
                                        const PhysicsStageOptions& options = {});

}  // namespace hoikit
