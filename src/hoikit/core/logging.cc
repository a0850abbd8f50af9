#include "hoikit/core/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <atomic>

namespace hoikit {
namespace {
std::atomic<bool> g_quiet{false};
}

void InitLogging(Verbosity verbosity) {
  auto logger = spdlog::stderr_color_mt("hoikit");
  logger->set_pattern("[%l] %v");
  switch (verbosity) {
    case Verbosity::kQuiet:
      logger->set_level(spdlog::level::warn);
      break;
    case Verbosity::kNormal:
      logger->set_level(spdlog::level::info);
      break;
    case Verbosity::kVerbose:
      logger->set_level(spdlog::level::debug);
      break;
  }
  g_quiet = verbosity == Verbosity::kQuiet;
  spdlog::set_default_logger(logger);
}

bool IsQuiet() { return g_quiet; }

}  // namespace hoikit
