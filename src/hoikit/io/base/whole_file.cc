#include "hoikit/io/base/whole_file.h"

#include <fstream>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {

std::string ReadWholeFile(const std::filesystem::path& path, std::string what,
                          std::string hint) {
  std::ifstream in(path, std::ios::binary);
  std::error_code error;
  if (!in || std::filesystem::is_directory(path, error)) {
    ThrowCannotRead(path, what, hint.empty() ? "check the path" : hint);
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) ThrowIo("read failed", {path.string()});
  return content.str();
}

}  // namespace hoikit
