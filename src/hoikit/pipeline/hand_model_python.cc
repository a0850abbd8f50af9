#include "hoikit/pipeline/hand_model_python.h"

#include <cstdlib>
#include <string>
#include <vector>

#include "hoikit/core/error.h"

namespace hoikit {

std::filesystem::path FindManoTools(const std::filesystem::path& executable_dir) {
  std::vector<std::filesystem::path> candidates;
  if (const char* tools = std::getenv("HOIKIT_TOOLS_DIR")) {
    candidates.push_back(std::filesystem::path(tools) / "mano");
  }
  if (!executable_dir.empty()) {
    candidates.push_back(executable_dir / ".." / "share" / "hoikit" / "tools" / "mano");
  }
  candidates.push_back(std::filesystem::path(HOIKIT_SOURCE_DIR) / "tools" / "mano");
  std::string looked;
  for (const auto& dir : candidates) {
    if (std::filesystem::is_regular_file(dir / "import_mano.py")) {
      return std::filesystem::weakly_canonical(dir);
    }
    looked += (looked.empty() ? "" : ", ") + dir.string();
  }
  ThrowIo("cannot find hoikit's MANO tools (import_mano.py) in " + looked, {},
          "set HOIKIT_TOOLS_DIR to the folder holding mano/import_mano.py");
}

}  // namespace hoikit
