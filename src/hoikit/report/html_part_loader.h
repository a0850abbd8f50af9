// How the HTML report's data loaders (html_session_data.cc, html_hands_data.cc) read one
// part: a missing file makes the part absent with a hint, a file that cannot be read
// makes it absent with the reader's message, which is also listed once among the
// page's problems (the system's failures marked, for exit code 4).
#pragma once

#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/report/html_report_part.h"

namespace hoikit {

inline bool IsReportFile(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// Collects the parts' failures; a message is listed once (the compare stage reads
// files that have their own parts too).
class ReportProblems {
 public:
  ReportProblems(std::vector<std::string>* list, bool* io) : list_(list), io_(io) {}
  // Runs fn; returns its failure's message, or empty.
  template <class Fn>
  std::string Catch(const std::filesystem::path& path, Fn&& fn) {
    try {
      fn();
      return {};
    } catch (const Error& e) {
      *io_ = *io_ || e.kind() == ErrorKind::kIo;
      return Add(FormatError(e), e.message());
    } catch (const std::filesystem::filesystem_error& e) {
      *io_ = true;
      return Add(e.what(), e.what());
    } catch (const std::exception& e) {  // a library's own (OpenCV's parser)
      return Add(path.string() + ": " + e.what(), e.what());
    }
  }

 private:
  std::string Add(const std::string& message, const std::string& what) {
    const bool seen = std::any_of(
        list_->begin(), list_->end(),
        [&](const std::string& m) { return m.find(what) != std::string::npos; });
    if (!seen) list_->push_back(message);
    return message;
  }
  std::vector<std::string>* list_;
  bool* io_;
};

// The part read from `path` by `read`; absent with `hint` when the file is missing.
template <class T, class Read>
ReportPart<T> LoadReportPart(const std::filesystem::path& path, const std::string& hint,
                             ReportProblems& problems, Read&& read) {
  ReportPart<T> part;
  if (!IsReportFile(path)) {
    part.absent = path.string() + " not found" + (hint.empty() ? "" : " (" + hint + ")");
    return part;
  }
  part.absent = problems.Catch(path, [&] { part.value = read(path); });
  return part;
}

}  // namespace hoikit
