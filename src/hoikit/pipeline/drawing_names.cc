#include "hoikit/pipeline/drawing_names.h"

#include <map>
#include <set>

namespace hoikit {

std::vector<std::string> StillImageDrawingNames(
    const std::vector<std::filesystem::path>& images) {
  std::map<std::string, int> stem_count;
  for (const auto& image : images) ++stem_count[image.stem().string()];
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const auto& image : images) {
    std::string base = image.stem().string();
    const std::string extension = image.extension().string();
    if (stem_count[base] > 1 && !extension.empty()) base += "_" + extension.substr(1);
    std::string name = base + ".png";
    for (int n = 2; taken.count(name) > 0; ++n) {
      name = base + "_" + std::to_string(n) + ".png";
    }
    taken.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace hoikit
