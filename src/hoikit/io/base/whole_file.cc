#include "hoikit/io/base/whole_file.h"

#include <fstream>
#include <sstream>

#include "hoikit/core/error.h"

namespace hoikit {

std::string ReadWholeFile(const std::filesystem::path& path, std::string what,
                          std::string hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowIo(std::move(what), {path.string()}, std::move(hint));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) ThrowIo("read failed", {path.string()});
  return content.str();
}

}  // namespace hoikit
