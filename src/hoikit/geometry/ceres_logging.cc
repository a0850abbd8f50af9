#include "hoikit/geometry/ceres_logging.h"

#include <glog/logging.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <string_view>

namespace hoikit {
namespace {

class SpdlogSink : public google::LogSink {
 public:
  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line, const google::LogMessageTime& /*time*/,
            const char* message, size_t message_len) override {
    const std::string_view text(message, message_len);
    const spdlog::level::level_enum level =
        severity >= google::GLOG_ERROR ? spdlog::level::warn : spdlog::level::debug;
    spdlog::log(level, "ceres ({}:{}): {}", base_filename, line, text);
  }
};

}  // namespace

void RouteCeresLogging(const char* program) {
  static std::once_flag once;
  std::call_once(once, [program] {
    static SpdlogSink sink;  // lives as long as the process
    FLAGS_logtostderr = false;
    FLAGS_alsologtostderr = false;
    FLAGS_stderrthreshold = google::GLOG_FATAL;
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging(program);
    // An empty base name writes no log file for that severity.
    for (google::LogSeverity s : {google::GLOG_INFO, google::GLOG_WARNING,
                                  google::GLOG_ERROR, google::GLOG_FATAL}) {
      google::SetLogDestination(s, "");
    }
    google::AddLogSink(&sink);
  });
}

}  // namespace hoikit
