// Running hoikit's Python tools (tools/mano/) from a stage: where the scripts are (the
// run itself is core/subprocess.h). Only Debian's Python
// (python3 with python3-numpy, scripts/setup.sh) is needed; nothing is installed or
// downloaded at run time.
#pragma once

#include <filesystem>

namespace hoikit {

// The folder of the MANO tools (import_mano.py, hkm.py), first that exists of:
// $HOIKIT_TOOLS_DIR/mano, EXECUTABLE_DIR/../share/hoikit/tools/mano (an installed
// hoikit), the source tree's tools/mano (fixed at configure time). Throws
// hoikit::Error (kIo) listing the places looked in when none has import_mano.py.
std::filesystem::path FindManoTools(const std::filesystem::path& executable_dir);

}  // namespace hoikit
