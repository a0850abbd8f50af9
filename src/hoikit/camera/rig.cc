#include "hoikit/camera/rig.h"

namespace hoikit {

const RigCamera* Rig::Find(const std::string& name) const {
  for (const auto& c : cameras) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

RigCamera* Rig::Find(const std::string& name) {
  for (auto& c : cameras) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<std::string> Rig::Names() const {
  std::vector<std::string> names;
  for (const auto& c : cameras) names.push_back(c.name);
  return names;
}

}  // namespace hoikit
