// What `hoikit physics` prints: the equilibrium check per step and the mass and centre
// of mass from the fingertip forces with their identifiability, as text or JSON (SI
// units; the text shows g, mm and degrees too).
//
// JSON: {"session", "poses", "used_steps", "skipped_steps", "seconds",
//  "equilibrium": null | {"reference", "mass_kg", "inconsistent",
//    "max_residual_sigma", "max_friction_needed",
//    "steps": [{"step", "residual_force_n": [3], "residual_torque_nm": [3],
//      "residual_sigma", "friction_needed": [per finger of forces.csv],
//      "max_friction_needed", "lost_contact", "misread", "slipped"}]},
//  "estimate": {"contact_model", "parameters", "steps", "equations", "rank",
//    "condition_number" (null when rank-deficient), "determined_condition_number",
//    "undetermined": [...], "chi2_per_dof", "covariance_scale", "rotation_span_rad",
//    "finger_axes": {"along", "across", "height": [3] (object frame)},
//    "finger_origin": [3],
//    "components": [{"name", "identifiable", "value" (null unless identifiable),
//      "sigma" (null when not determined), "reason", "truth", "error"}],
//    "covariance": [[4] x 4], "com_in_object": [3] | null,
//    "com_covariance_in_object": [[3] x 3] | null}}
// "truth" and "error" (estimate - truth) appear when the session has
// ground_truth/mass_properties.yaml; CoM components are in the finger axes.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/physics_stage.h"

namespace hoikit {

nlohmann::json PhysicsJson(const PhysicsStageSummary& summary);
void PrintPhysics(const PhysicsStageSummary& summary, FILE* out);

}  // namespace hoikit
