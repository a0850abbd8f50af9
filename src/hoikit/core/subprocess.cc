#include "hoikit/core/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hoikit/core/error.h"

extern char** environ;

namespace hoikit {
namespace {

std::string ReadAndRemove(const std::filesystem::path& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream buffer;
      buffer << in.rdbuf();
      text = buffer.str();
    }
  }
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  return text;
}

// A private temporary file name for one stream of one child process (unique across
// the threads of this process).
std::filesystem::path CaptureFile(const char* stream) {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         ("hoikit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
          stream + ".txt");
}

}  // namespace

ProcessResult RunProcessToFiles(const std::filesystem::path& program,
                                const std::vector<std::string>& arguments,
                                const std::filesystem::path& standard_output,
                                const std::filesystem::path& standard_error,
                                const std::string& hint) {
  std::vector<std::string> argv_strings = {program.string()};
  argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (const auto& file : {standard_output, standard_error}) {
    // Opened here first, so a folder that cannot be written is named, not a child's
    // failure to start.
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) ThrowIo("cannot write " + file.string() + ": " + std::strerror(errno));
    ::close(fd);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, standard_output.c_str(),
                                   O_WRONLY | O_TRUNC, 0644);
  if (standard_error == standard_output) {
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, standard_error.c_str(),
                                     O_WRONLY | O_TRUNC, 0644);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ThrowIo("cannot run " + program.string() + ": " + std::strerror(spawned), {}, hint);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

ProcessResult RunProcess(const std::filesystem::path& program,
                         const std::vector<std::string>& arguments,
                         const std::string& hint) {
  const std::filesystem::path out_file = CaptureFile("stdout");
  const std::filesystem::path err_file = CaptureFile("stderr");
  ProcessResult result;
  try {
    result = RunProcessToFiles(program, arguments, out_file, err_file, hint);
  } catch (...) {
    ReadAndRemove(out_file);
    ReadAndRemove(err_file);
    throw;
  }
  result.standard_output = ReadAndRemove(out_file);
  result.standard_error = ReadAndRemove(err_file);
  return result;
}

std::filesystem::path CurrentExecutable(const char* argv0) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) return self;
  return std::filesystem::absolute(argv0, error);
}

}  // namespace hoikit
