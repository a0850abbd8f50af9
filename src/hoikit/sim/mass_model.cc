#include "hoikit/sim/mass_model.h"

#include <algorithm>
#include <numeric>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"

namespace hoikit {

void ModularObjectOptions::Check() const {
  HOIKIT_CHECK_OPTION(ModularObjectOptions, shell_mass_kg, shell_mass_kg > 0);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, cavities_x, cavities_x >= 1);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, cavities_y, cavities_y >= 1);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, num_bars,
                      num_bars >= 0 && num_bars <= cavities_x * cavities_y);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, bar_density, bar_density > 0);
}

Eigen::Matrix3d CuboidInertia(double mass, const Eigen::Vector3d& d) {
  const double x2 = d.x() * d.x(), y2 = d.y() * d.y(), z2 = d.z() * d.z();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  inertia(0, 0) = mass / 12.0 * (y2 + z2);
  inertia(1, 1) = mass / 12.0 * (x2 + z2);
  inertia(2, 2) = mass / 12.0 * (x2 + y2);
  return inertia;
}

Eigen::Vector3d ModularObject::CavityCentre(int index) const {
  const int ix = index % options.cavities_x, iy = index / options.cavities_x;
  // Cavities fill the inner 80 % of the footprint (the walls take the rest).
  const double px = 0.8 * options.dims.x() / options.cavities_x;
  const double py = 0.8 * options.dims.y() / options.cavities_y;
  return {(ix - (options.cavities_x - 1) / 2.0) * px,
          (iy - (options.cavities_y - 1) / 2.0) * py, 0.0};
}

ModularObject MakeModularObject(const ModularObjectOptions& options, std::uint64_t seed) {
  options.Check();
  ModularObject object;
  object.options = options;
  std::vector<int> all(options.cavities_x * options.cavities_y);
  std::iota(all.begin(), all.end(), 0);
  Rng rng(seed, 31);
  for (int i = 0; i < options.num_bars; ++i) {  // partial Fisher-Yates
    const int j = i + static_cast<int>(rng.Uniform() * (all.size() - i));
    std::swap(all[i], all[j]);
  }
  object.filled.assign(all.begin(), all.begin() + options.num_bars);
  std::sort(object.filled.begin(), object.filled.end());

  const double bar_mass = options.bar_density * options.bar_dims.prod();
  MassProperties& m = object.mass;
  m.mass_kg = options.shell_mass_kg + bar_mass * options.num_bars;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // shell centred at origin
  for (const int c : object.filled) first_moment += bar_mass * object.CavityCentre(c);
  m.com_in_object = first_moment / m.mass_kg;
  // Parallel axis theorem: I_com = sum (I_i + m_i (|d|^2 1 - d d^T)), d = c_i - com.
  auto shifted = [&](double mass, const Eigen::Matrix3d& inertia,
                     const Eigen::Vector3d& c) {
    const double d[3] = {c.x() - m.com_in_object.x(), c.y() - m.com_in_object.y(),
                         c.z() - m.com_in_object.z()};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    Eigen::Matrix3d out = inertia;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) out(i, j) += mass * ((i == j ? d2 : 0.0) - d[i] * d[j]);
    }
    return out;
  };
  m.inertia_about_com =
      shifted(options.shell_mass_kg, CuboidInertia(options.shell_mass_kg, options.dims),
              Eigen::Vector3d::Zero());
  for (const int c : object.filled) {
    m.inertia_about_com += shifted(bar_mass, CuboidInertia(bar_mass, options.bar_dims),
                                   object.CavityCentre(c));
  }
  return object;
}

}  // namespace hoikit
