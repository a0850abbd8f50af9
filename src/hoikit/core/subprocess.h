// Running another program and waiting for it: no shell (arguments are passed as they
// are), standard output and error captured in memory or written to files. Used to run
// hoikit's Python tools and, in `hoikit batch`, hoikit's own stages one process per
// session. Thread-safe: several threads may each run a process at once.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ProcessResult {
  int exit_code = 0;  // the exit status; 128 + N when killed by signal N
  std::string standard_error;   // what it wrote on stderr (RunProcess only)
  std::string standard_output;  // what it wrote on stdout (RunProcess only)
};

// Runs `program` (looked up on PATH when it has no "/") with `arguments` and waits for
// it, capturing both streams. Throws
// hoikit::Error (kIo) naming the program when it cannot be started (missing, not
// executable), with `hint`.
ProcessResult RunProcess(const std::filesystem::path& program,
                         const std::vector<std::string>& arguments,
                         const std::string& hint);

// The same with stdout and stderr written to the given files (created or truncated;
// the same path twice interleaves both streams in one file, as `>log 2>&1` does). The
// result's strings stay empty. Throws kIo naming a file that cannot be created.
ProcessResult RunProcessToFiles(const std::filesystem::path& program,
                                const std::vector<std::string>& arguments,
                                const std::filesystem::path& standard_output,
                                const std::filesystem::path& standard_error,
                                const std::string& hint);

// This program's own executable (/proc/self/exe), or `argv0` made absolute when that
// link cannot be read.
std::filesystem::path CurrentExecutable(const char* argv0);

}  // namespace hoikit
