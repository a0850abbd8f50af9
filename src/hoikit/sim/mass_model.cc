#include "hoikit/sim/mass_model.h"

#include <algorithm>
#include <numeric>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"
#include "hoikit/physics/materials.h"

namespace hoikit {

void ModularObjectOptions::Check() const {
  HOIKIT_CHECK_OPTION(ModularObjectOptions, shell_mass_kg, shell_mass_kg > 0);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, cavities_x, cavities_x >= 1);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, cavities_y, cavities_y >= 1);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, num_bars,
                      num_bars >= 0 && num_bars <= cavities_x * cavities_y);
  HOIKIT_CHECK_OPTION(ModularObjectOptions, bar_material,
                      MaterialDensity(bar_material).has_value());
}

double ModularObjectOptions::BarDensity() const { return *MaterialDensity(bar_material); }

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

  ModularObjectConfig& config = object.config;
  config.shell.dims_m = options.dims;
  config.shell.filling.mass_kg = options.shell_mass_kg;
  config.cavities.nx = options.cavities_x;
  config.cavities.ny = options.cavities_y;
  config.cavities.pitch_m = Eigen::Vector2d(0.8 * options.dims.x() / options.cavities_x,
                                            0.8 * options.dims.y() / options.cavities_y);
  for (const int c : object.filled) {
    config.inserts.push_back(
        {c, options.bar_dims, {0.0, options.bar_material, options.BarDensity()}});
  }
  object.mass = ComputeModularObjectMass(config).total;
  return object;
}

}  // namespace hoikit
