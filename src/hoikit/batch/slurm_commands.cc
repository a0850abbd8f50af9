#include "hoikit/batch/slurm_commands.h"

#include <algorithm>
#include <cctype>

#include "hoikit/core/check.h"

namespace hoikit {

void SlurmOptions::Check() const {
  HOIKIT_CHECK_OPTION(SlurmOptions, array_max, array_max >= 0);
  HOIKIT_CHECK_OPTION(SlurmOptions, cpus_per_task, cpus_per_task >= 1);
  HOIKIT_CHECK_OPTION(SlurmOptions, poll_s, poll_s > 0 && poll_s <= 600);
}

std::vector<std::string> SbatchArguments(const SlurmOptions& options, const std::string& name,
                                         int tasks, const std::filesystem::path& script,
                                         const std::filesystem::path& log_pattern,
                                         const std::optional<std::string>& after_job) {
  std::string array = "0-" + std::to_string(tasks - 1);
  if (options.array_max > 0) array += "%" + std::to_string(options.array_max);
  std::vector<std::string> args = {"--parsable",
                                   "--job-name=" + name,
                                   "--array=" + array,
                                   "--cpus-per-task=" + std::to_string(options.cpus_per_task),
                                   "--output=" + log_pattern.string()};
  if (!options.partition.empty()) args.push_back("--partition=" + options.partition);
  if (!options.time.empty()) args.push_back("--time=" + options.time);
  if (!options.mem.empty()) args.push_back("--mem=" + options.mem);
  if (after_job) {
    args.push_back("--dependency=aftercorr:" + *after_job);
    args.push_back("--kill-on-invalid-dep=yes");
  }
  args.push_back(script.string());
  return args;
}

std::optional<std::string> ParseSbatchJobId(std::string_view answer) {
  while (!answer.empty() && std::isspace(static_cast<unsigned char>(answer.back()))) {
    answer.remove_suffix(1);
  }
  const std::string_view id = answer.substr(0, answer.find(';'));
  if (id.empty() || !std::all_of(id.begin(), id.end(),
                                 [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    return std::nullopt;
  }
  return std::string(id);
}

std::vector<std::string> SqueueArguments(const std::vector<std::string>& jobs) {
  std::string list;
  for (const std::string& j : jobs) list += (list.empty() ? "" : ",") + j;
  return {"--noheader", "--array", "--jobs=" + list, "--format=%i %T"};
}

std::string ShellQuote(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_./=:,@+-").find(c) != std::string_view::npos;
  });
  if (plain) return text;
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace hoikit
