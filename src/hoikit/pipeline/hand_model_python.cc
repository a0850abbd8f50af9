#include "hoikit/pipeline/hand_model_python.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

extern char** environ;

namespace hoikit {
namespace {

// A temporary file name for one stream of one child process.
std::filesystem::path CaptureFile(const char* stream) {
  return std::filesystem::temp_directory_path() /
         ("hoikit_" + std::to_string(::getpid()) + "_" + stream + ".txt");
}

}  // namespace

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

ProcessResult RunProcess(const std::filesystem::path& program,
                         const std::vector<std::string>& arguments,
                         const std::string& hint) {
  std::vector<std::string> argv_strings = {program.string()};
  argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::filesystem::path out_file = CaptureFile("stdout");
  const std::filesystem::path err_file = CaptureFile("stderr");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ThrowIo("cannot run " + program.string() + ": " + std::strerror(spawned), {}, hint);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::error_code ignored;
  if (std::filesystem::exists(out_file)) result.standard_output = ReadWholeFile(out_file);
  if (std::filesystem::exists(err_file)) result.standard_error = ReadWholeFile(err_file);
  std::filesystem::remove(out_file, ignored);
  std::filesystem::remove(err_file, ignored);
  return result;
}

}  // namespace hoikit
