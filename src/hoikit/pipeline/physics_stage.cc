#include "hoikit/pipeline/physics_stage.h"

#include <fmt/format.h>

#include <chrono>
#include <map>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/physics/mass_properties_yaml.h"
#include "hoikit/io/physics/modular_object_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

struct ContactGeometry {
  Eigen::Vector3d point, normal;
};
using ContactMap = std::map<std::pair<int, std::string>, ContactGeometry>;

ContactMap ReadContacts(const SessionLayout& layout, bool truth) {
  ContactMap out;
  if (truth) {
    RequireInputFile(layout.TrueContactForces(), "a synthetic session has it; use results/");
    for (const ContactForceRow& r : ReadContactForcesCsv(layout.TrueContactForces())) {
      out[{r.step, r.finger}] = {r.point_in_object, r.normal_in_object};
    }
  } else {
    const fs::path path = layout.Results().Contacts();
    RequireInputFile(path, "run hoikit track first");
    for (const ContactRow& r : ReadContactsCsv(path)) {
      out[{r.step, r.finger}] = {r.point_in_object, r.normal_in_object};
    }
  }
  return out;
}

// The check's mass properties: a configuration or a mass-properties file.
MassProperties ReadReference(const fs::path& path) {
  if (IsModularObjectYaml(path)) {
    return ComputeModularObjectMass(ReadModularObjectYaml(path)).total;
  }
  return ReadMassPropertiesYaml(path);
}

std::string ComponentText(const EstimatedComponent& c) {
  const bool mass = c.name == "mass_kg";
  const std::string name = mass ? "mass" : c.name.substr(4, c.name.size() - 6);
  if (!c.identifiable) return name + " not identifiable";
  return mass ? fmt::format("mass {:.1f} +- {:.1f} g", 1e3 * c.value, 1e3 * c.sigma)
              : fmt::format("CoM {} {:.2f} +- {:.2f} mm", name, 1e3 * c.value,
                            1e3 * c.sigma);
}

}  // namespace

void PhysicsStageOptions::Check() const {
  HOIKIT_CHECK_OPTION(PhysicsStageOptions, gravity_m_s2, gravity_m_s2 > 0);
  equilibrium.Check();
  estimate.Check();
}

std::string PhysicsStageSummary::BriefReport() const {
  std::string text = fmt::format("Physics of {} ({} poses, {} steps", session.string(),
                                 poses, used_steps.size());
  if (!skipped_steps.empty()) text += fmt::format(", {} skipped", skipped_steps.size());
  text += "): ";
  if (reference) {
    text += fmt::format(
        "equilibrium {} of {} steps inconsistent (largest residual {:.1f} sigma, "
        "friction "
        "up to {:.2f}); ",
        equilibrium.inconsistent, equilibrium.steps.size(),
        equilibrium.max_residual_sigma, equilibrium.max_friction_needed);
  } else {
    text += "no mass properties to check the equilibrium with; ";
  }
  text += "from the forces";
  const char* separator = " ";
  for (const EstimatedComponent& c : estimate.components) {
    text += separator + ComponentText(c);
    separator = ", ";
  }
  return text + ".";
}

PhysicsStageSummary CheckSessionPhysics(const fs::path& session,
                                        const PhysicsStageOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const SessionLayout layout(session);
  PhysicsStageSummary summary;
  summary.session = session;
  summary.poses = options.use_truth ? "ground_truth" : "results";
  ReadSessionSpec(layout.SessionYaml());  // a session, and a readable one
  RequireInputFile(layout.Forces(), "");
  const ForceReadings readings = ReadForcesCsv(layout.Forces());
  const SessionFiles files = options.use_truth ? layout.GroundTruth() : layout.Results();
  RequireInputFile(files.ObjectPoses(), options.use_truth ? "" : "run hoikit track first");
  const PoseSequence objects = ReadPosesYaml(files.ObjectPoses());
  const ContactMap contacts = ReadContacts(layout, options.use_truth);

  std::vector<GraspStep> steps;
  for (std::size_t row = 0; row < readings.steps.size(); ++row) {
    const int k = readings.steps[row].step;
    const Rigid3d* box_from_object = objects.Find(k);
    GraspStep step;
    step.step = k;
    bool complete = box_from_object != nullptr;
    for (const std::string& finger : readings.fingers) {
      const auto it = contacts.find({k, finger});
      if (it == contacts.end()) {
        complete = false;
        continue;
      }
      step.contacts.push_back(
          {finger, it->second.point, it->second.normal, readings.Force(row, finger)});
    }
    if (!complete) {
      summary.skipped_steps.push_back(k);
      continue;
    }
    step.gravity_in_object = box_from_object->RotationMatrix().transpose() *
                             Eigen::Vector3d(0, 0, -options.gravity_m_s2);
    steps.push_back(step);
    summary.used_steps.push_back(k);
  }

  summary.reference_file = options.object;
  if (summary.reference_file.empty()) {
    if (fs::exists(layout.ObjectConfig())) {
      summary.reference_file = layout.ObjectConfig();
    } else if (fs::exists(layout.GroundTruth().MassProperties())) {
      summary.reference_file = layout.GroundTruth().MassProperties();
    }
  }
  if (!summary.reference_file.empty()) {
    summary.reference = ReadReference(summary.reference_file);
    summary.equilibrium =
        CheckEquilibrium(steps, *summary.reference, options.equilibrium);
  }
  if (fs::exists(layout.GroundTruth().MassProperties())) {
    summary.truth = ReadMassPropertiesYaml(layout.GroundTruth().MassProperties());
  }
  summary.estimate = EstimateComFromForces(steps, options.estimate);
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
