#include "hoikit/pipeline/camera_choice.h"

#include <algorithm>

#include "hoikit/core/error.h"

namespace hoikit {

void RequireKnownCamera(const std::string& camera, const std::vector<std::string>& cameras,
                        const std::string& among, const std::string& option) {
  if (std::find(cameras.begin(), cameras.end(), camera) != cameras.end()) return;
  std::string names;
  for (const std::string& c : cameras) names += (names.empty() ? "" : ", ") + c;
  throw Error(ErrorKind::kUsage,
              "no camera '" + camera + "' among " + among + ": " +
                  (names.empty() ? "(none)" : names),
              {"", 0, option});
}

}  // namespace hoikit
