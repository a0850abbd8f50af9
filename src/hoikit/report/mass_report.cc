#include "hoikit/report/mass_report.h"

#include <fmt/format.h>

#include <map>
#include <string>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {


nlohmann::json Rows(const Eigen::Matrix3d& m) {
  return {JsonVector(m.row(0)), JsonVector(m.row(1)), JsonVector(m.row(2))};
}

std::string FillingText(const Filling& f) {
  return f.Weighed() ? fmt::format("{:.3f} g (weighed)", 1e3 * f.mass_kg)
                     : fmt::format("{} {:.0f} kg/m^3", f.material, f.density_kg_m3);
}

}  // namespace

nlohmann::json MassJson(const MassStageSummary& s) {
  const MassProperties& m = s.mass.total;
  nlohmann::json j;
  j["config"] = s.config.string();
  j["mass_kg"] = m.mass_kg;
  j["com_in_object"] = JsonVector(m.com_in_object);
  j["inertia_about_com"] = Rows(m.inertia_about_com);
  j["principal_moments"] = JsonVector(s.principal.moments);
  j["principal_axes"] = Rows(s.principal.axes.transpose());
  j["shell_mass_kg"] = s.mass.shell_mass_kg;
  j["shell_density_kg_m3"] = s.mass.shell_density_kg_m3;
  j["insert_mass_kg"] = s.mass.insert_mass_kg;
  j["cover_mass_kg"] = s.mass.cover_mass_kg;
  j["cavities"] = s.object.cavities.Count();
  j["inserts"] = s.object.inserts.size();
  j["out"] = s.out.empty() ? nlohmann::json() : nlohmann::json(s.out.string());
  j["seconds"] = s.seconds;
  return j;
}

void PrintMass(const MassStageSummary& s, FILE* out) {
  const MassProperties& m = s.mass.total;
  const ModularObjectConfig& o = s.object;
  std::fprintf(out, "hoikit mass: %s\n", s.config.string().c_str());
  std::fprintf(out, "  shell          %.1f x %.1f x %.1f mm%s, %s -> %.3f g\n",
               1e3 * o.shell.dims_m.x(), 1e3 * o.shell.dims_m.y(),
               1e3 * o.shell.dims_m.z(), o.shell.mesh ? " (mesh)" : "",
               FillingText(o.shell.filling).c_str(), 1e3 * s.mass.shell_mass_kg);
  std::map<std::string, int> kinds;
  for (const ModularInsert& insert : o.inserts) ++kinds[FillingText(insert.filling)];
  std::string list;
  for (const auto& [kind, count] : kinds) {
    list += fmt::format("{}{} x {}", list.empty() ? "" : ", ", count, kind);
  }
  std::fprintf(out, "  inserts        %zu of %d cavities%s%s\n", o.inserts.size(),
               o.cavities.Count(), list.empty() ? "" : ": ", list.c_str());
  if (o.cover) {
    std::fprintf(out, "  cover          %s -> %.3f g\n",
                 FillingText(o.cover->filling).c_str(), 1e3 * s.mass.cover_mass_kg);
  }
  std::fprintf(out, "  mass           %.17g kg (%.3f g)\n", m.mass_kg, 1e3 * m.mass_kg);
  const Eigen::Vector3d& c = m.com_in_object;
  std::fprintf(out, "  centre of mass [%.17g, %.17g, %.17g] m, object frame\n", c.x(),
               c.y(), c.z());
  std::fprintf(out, "  inertia about the centre of mass, object axes, kg m^2:\n");
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector3d row = m.inertia_about_com.row(r);
    std::fprintf(out, "                 [%.17g, %.17g, %.17g]\n", row.x(), row.y(),
                 row.z());
  }
  std::fprintf(out, "  principal moments, kg m^2, and axes (object frame):\n");
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = s.principal.axes.col(k);
    std::fprintf(out, "                 %.6e along (%+.4f, %+.4f, %+.4f)\n",
                 s.principal.moments(k), a.x(), a.y(), a.z());
  }
  if (!s.out.empty()) std::fprintf(out, "  wrote          %s\n", s.out.string().c_str());
}

}  // namespace hoikit
