#include "hoikit/report/physics_report.h"

#include <fmt/format.h>

#include <numbers>
#include <string>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {


// The truth of component j (0 mass, 1-3 CoM in the finger axes), when known.
std::optional<double> Truth(const PhysicsStageSummary& s, int j) {
  if (!s.truth) return std::nullopt;
  if (j == 0) return s.truth->mass_kg;
  return s.estimate.InFingerAxes(s.truth->com_in_object)(j - 1);
}

nlohmann::json EquilibriumJson(const PhysicsStageSummary& s) {
  if (!s.reference) return nullptr;
  const EquilibriumCheck& e = s.equilibrium;
  nlohmann::json j = {{"reference", s.reference_file.string()},
                      {"mass_kg", s.reference->mass_kg},
                      {"inconsistent", e.inconsistent},
                      {"max_residual_sigma", e.max_residual_sigma},
                      {"max_friction_needed", e.max_friction_needed}};
  j["steps"] = nlohmann::json::array();
  for (const StepEquilibrium& step : e.steps) {
    j["steps"].push_back({{"step", step.step},
                          {"residual_force_n", JsonVector(step.residual_force_n)},
                          {"residual_torque_nm", JsonVector(step.residual_torque_nm)},
                          {"residual_sigma", step.residual_sigma},
                          {"friction_needed", step.friction_needed},
                          {"max_friction_needed", step.max_friction_needed},
                          {"lost_contact", step.lost_contact},
                          {"misread", step.misread},
                          {"slipped", step.slipped}});
  }
  return j;
}

}  // namespace

nlohmann::json PhysicsJson(const PhysicsStageSummary& s) {
  const ComFromForces& e = s.estimate;
  nlohmann::json est = {
      {"contact_model", e.contact_model},
      {"parameters", e.parameters},
      {"steps", e.steps},
      {"equations", e.equations},
      {"rank", e.rank},
      {"condition_number",
       e.condition_number > 0 ? nlohmann::json(e.condition_number) : nlohmann::json()},
      {"determined_condition_number", e.determined_condition_number},
      {"undetermined", e.undetermined},
      {"chi2_per_dof", e.chi2_per_dof},
      {"covariance_scale", e.covariance_scale},
      {"rotation_span_rad", e.rotation_span_rad},
      {"finger_axes",
       {{"along", JsonVector(e.finger_axes.col(0))},
        {"across", JsonVector(e.finger_axes.col(1))},
        {"height", JsonVector(e.finger_axes.col(2))}}},
      {"finger_origin", JsonVector(e.finger_origin)}};
  est["components"] = nlohmann::json::array();
  for (std::size_t j = 0; j < e.components.size(); ++j) {
    const EstimatedComponent& c = e.components[j];
    const bool determined = c.sigma > 0;
    nlohmann::json jc = {
        {"name", c.name},
        {"identifiable", c.identifiable},
        {"value", c.identifiable ? nlohmann::json(c.value) : nlohmann::json()},
        {"sigma", determined ? nlohmann::json(c.sigma) : nlohmann::json()},
        {"reason", c.reason}};
    if (const auto truth = Truth(s, static_cast<int>(j))) {
      jc["truth"] = *truth;
      jc["error"] = c.identifiable ? nlohmann::json(c.value - *truth) : nlohmann::json();
    }
    est["components"].push_back(jc);
  }
  est["covariance"] = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    est["covariance"].push_back(
        {e.covariance(r, 0), e.covariance(r, 1), e.covariance(r, 2), e.covariance(r, 3)});
  }
  const auto com = e.ComInObject();
  est["com_in_object"] = com ? JsonVector(*com) : nlohmann::json();
  if (com) {
    const Eigen::Matrix3d c = e.ComCovarianceInObject();
    est["com_covariance_in_object"] = {JsonVector(c.row(0)), JsonVector(c.row(1)),
                                       JsonVector(c.row(2))};
  } else {
    est["com_covariance_in_object"] = nullptr;
  }
  return {{"session", s.session.string()},
          {"poses", s.poses},
          {"used_steps", s.used_steps},
          {"skipped_steps", s.skipped_steps},
          {"seconds", s.seconds},
          {"equilibrium", EquilibriumJson(s)},
          {"estimate", est}};
}

void PrintPhysics(const PhysicsStageSummary& s, FILE* out) {
  const ComFromForces& e = s.estimate;
  std::fprintf(out, "hoikit physics: %s (%s poses, %zu steps", s.session.string().c_str(),
               s.poses.c_str(), s.used_steps.size());
  if (!s.skipped_steps.empty())
    std::fprintf(out, ", %zu skipped", s.skipped_steps.size());
  std::fprintf(out, ")\n");
  if (s.reference) {
    const EquilibriumCheck& q = s.equilibrium;
    std::fprintf(out,
                 "equilibrium with %s (%.3f g): %d of %zu steps inconsistent, largest "
                 "residual %.1f sigma, friction needed up to %.2f\n",
                 s.reference_file.string().c_str(), 1e3 * s.reference->mass_kg,
                 q.inconsistent, q.steps.size(), q.max_residual_sigma,
                 q.max_friction_needed);
    std::fprintf(out, "  step  residual_N  sigma  friction  flags\n");
    for (const StepEquilibrium& step : q.steps) {
      std::string flags;
      if (step.lost_contact) flags += " lost-contact";
      if (step.misread) flags += " misread";
      if (step.slipped) flags += " slipped";
      std::fprintf(out, "  %4d  %10.4f  %5.1f  %8.2f %s\n", step.step,
                   step.residual_force_n.norm(), step.residual_sigma,
                   step.max_friction_needed, flags.empty() ? " ok" : flags.c_str());
    }
  } else {
    std::fprintf(out, "equilibrium: no object.yaml or ground truth to check against\n");
  }
  std::fprintf(out,
               "from the forces alone: %d steps, rotation span %.0f deg, rank %d of %zu, "
               "condition %s, chi2/dof %.2f\n",
               e.steps, e.rotation_span_rad * 180 / std::numbers::pi, e.rank,
               e.parameters.size(),
               e.condition_number > 0 ? fmt::format("{:.1f}", e.condition_number).c_str()
                                      : "inf (rank-deficient)",
               e.chi2_per_dof);
  std::fprintf(out, "  contact model: %s\n", e.contact_model.c_str());
  for (std::size_t j = 0; j < e.components.size(); ++j) {
    const EstimatedComponent& c = e.components[j];
    const double unit = 1e3;  // g or mm
    const char* u = j == 0 ? "g" : "mm";
    const std::string label =
        j == 0 ? "mass" : "CoM " + c.name.substr(4, c.name.size() - 6);
    const auto truth = Truth(s, static_cast<int>(j));
    if (c.identifiable) {
      std::fprintf(out, "  %-12s %9.3f +- %.3f %s", label.c_str(), unit * c.value,
                   unit * c.sigma, u);
      if (truth) {
        std::fprintf(out, "   truth %.3f, error %+.3f %s", unit * *truth,
                     unit * (c.value - *truth), u);
      }
      std::fprintf(out, "\n");
    } else {
      std::fprintf(out, "  %-12s not identifiable: %s\n", label.c_str(),
                   c.reason.c_str());
    }
  }
  const Eigen::Matrix3d& a = e.finger_axes;
  std::fprintf(out,
               "  finger axes (object frame): along (%.3f, %.3f, %.3f), across (%.3f, "
               "%.3f, %.3f), height (%.3f, %.3f, %.3f)\n",
               a(0, 0), a(1, 0), a(2, 0), a(0, 1), a(1, 1), a(2, 1), a(0, 2), a(1, 2),
               a(2, 2));
}

}  // namespace hoikit
