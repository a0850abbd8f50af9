#include "batch_sessions.h"

#include <glob.h>

#include <fstream>

#include "hoikit/core/error.h"

namespace hoikit::cli {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> ReadList(const fs::path& list) {
  std::ifstream in(list);
  if (!in) ThrowIo("cannot read the session list " + list.string());
  std::vector<fs::path> sessions;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    const fs::path p(line);
    sessions.push_back(p.is_absolute() ? p : list.parent_path() / p);
  }
  return sessions;
}

}  // namespace

std::vector<fs::path> ExpandSessions(const std::vector<std::string>& arguments) {
  std::vector<fs::path> sessions;
  for (const std::string& a : arguments) {
    if (a.find_first_of("*?[") != std::string::npos) {
      glob_t matches{};
      const int status = ::glob(a.c_str(), GLOB_ONLYDIR, nullptr, &matches);
      if (status != 0) {
        globfree(&matches);
        ThrowBadInput("no session folder matches " + a);
      }
      for (std::size_t i = 0; i < matches.gl_pathc; ++i) sessions.emplace_back(matches.gl_pathv[i]);
      globfree(&matches);
    } else if (fs::is_regular_file(a)) {
      for (fs::path& s : ReadList(a)) sessions.push_back(std::move(s));
    } else {
      sessions.emplace_back(a);
    }
  }
  return sessions;
}

}  // namespace hoikit::cli
