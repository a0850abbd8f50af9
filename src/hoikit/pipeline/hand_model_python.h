// Running hoikit's Python tools (tools/mano/) from a stage: where the scripts are and
// one process run with its exit code and its standard error. Only Debian's Python
// (python3 with python3-numpy, scripts/setup.sh) is needed; nothing is installed or
// downloaded at run time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

// The folder of the MANO tools (import_mano.py, hkm.py), first that exists of:
// $HOIKIT_TOOLS_DIR/mano, EXECUTABLE_DIR/../share/hoikit/tools/mano (an installed
// hoikit), the source tree's tools/mano (fixed at configure time). Throws
// hoikit::Error (kIo) listing the places looked in when none has import_mano.py.
std::filesystem::path FindManoTools(const std::filesystem::path& executable_dir);

struct ProcessResult {
  int exit_code = 0;           // the process's exit status
  std::string standard_error;  // what it wrote on stderr
  std::string standard_output;
};

// Runs `program` with `arguments` (no shell: arguments are passed as they are) and
// waits for it. Throws hoikit::Error (kIo) naming the program when it cannot be
// started (missing, not executable), with `hint`.
ProcessResult RunProcess(const std::filesystem::path& program,
                         const std::vector<std::string>& arguments,
                         const std::string& hint);

}  // namespace hoikit
