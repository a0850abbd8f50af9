#include "hoikit/object_pose/object_classes.h"

namespace hoikit {

ObjectClasses DefaultObjectClasses() {
  // Typical sizes (metres): a coffee cup, a mug with its handle (along x), a 0.5 l
  // bottle, a 330 ml can, a small carton, a paperback, a compact camera, a sneaker
  // (its length along z, the front).
  return {{"cup", {0.085, 0.095, 0.085}},  {"mug", {0.12, 0.10, 0.085}},
          {"bottle", {0.07, 0.22, 0.07}},  {"can", {0.066, 0.123, 0.066}},
          {"box", {0.15, 0.10, 0.08}},     {"book", {0.13, 0.20, 0.03}},
          {"camera", {0.12, 0.08, 0.07}},  {"shoe", {0.10, 0.11, 0.28}}};
}

std::string ObjectClassList(const ObjectClasses& classes) {
  std::string list;
  for (const auto& [name, size] : classes) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace hoikit
