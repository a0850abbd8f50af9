#include "common.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/core/parallel.h"
#include "option_checks.h"
#include "option_names.h"

namespace hoikit::cli {
namespace {

// libstdc++'s "filesystem error: cannot create directories: Not a directory [a/b]"
// without its first words: what failed, why, and the path.
std::string FileSystemErrorText(const std::filesystem::filesystem_error& e) {
  const std::string_view prefix = "filesystem error: ";
  std::string text = e.what();
  if (text.starts_with(prefix)) text.erase(0, prefix.size());
  return text;
}

// A violated option check as the user typed the option ("--pad: must be at least 0
// and finite, got -0.5"); the library's own words when no flag sets the field.
std::string OptionErrorText(const CLI::App& app, const OptionError& e) {
  const std::string flag = FlagForField(app, e.qualified_field());
  if (flag.empty()) return e.what();
  return flag + ": " + e.Requirement([&](std::string_view field) {
           return FlagForField(app, e.options_name() + "::" + std::string(field));
         });
}

// A usage error about an option-struct field (where.field "Struct::field", no file)
// names the flag that sets it instead.
std::string ErrorText(const CLI::App& app, const Error& e) {
  const ErrorLocation& where = e.where();
  if (e.kind() != ErrorKind::kUsage || !where.file.empty() || where.field.empty()) {
    return e.what();
  }
  const std::string flag = FlagForField(app, where.field);
  if (flag.empty()) return e.what();
  return Error(e.kind(), e.message(), {"", 0, flag}, e.hint()).what();
}

}  // namespace

void AddCommonFlags(CLI::App& app, CommonFlags* flags) {
  app.add_option("--threads", flags->threads, "Worker threads (0 = all cores)")
      ->check(AtLeast(0));
  app.add_flag("-q,--quiet", flags->quiet, "Only warnings and errors; no progress bars");
  app.add_flag("-v,--verbose", flags->verbose, "Debug messages");
}

void ApplyCommonFlags(const CommonFlags& flags) {
  InitLogging(flags.quiet     ? Verbosity::kQuiet
              : flags.verbose ? Verbosity::kVerbose
                              : Verbosity::kNormal);
  SetNumThreads(flags.threads);
}

int RunGuarded(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n\n%s", name.c_str(), e.what(), app.help().c_str());
    return 2;
  }
  try {
    return body();
  } catch (const OptionError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), OptionErrorText(app, e).c_str());
    return e.exit_code();
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), ErrorText(app, e).c_str());
    return e.exit_code();
  } catch (const std::filesystem::filesystem_error& e) {
    // A file-system call outside hoikit's own checks: an I/O failure on a path the
    // user named, not a bug.
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), FileSystemErrorText(e).c_str());
    return static_cast<int>(ErrorKind::kIo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", name.c_str(), e.what());
    return 1;
  }
}

}  // namespace hoikit::cli
