#include "hoikit/io/base/json_lines.h"

#include <fstream>

#include "hoikit/core/input_file.h"
#include "hoikit/io/base/json_value.h"

namespace hoikit {

void ForEachJsonLine(const std::filesystem::path& path, const JsonLineFn& on_line,
                     const std::string& cannot_read) {
  std::ifstream in(path);
  if (!in) ThrowCannotRead(path, cannot_read);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const ErrorLocation at(path.string(), number);
    on_line(JsonObject(ParseJsonText(line, at), at), at);
  }
  if (in.bad()) ThrowCannotRead(path, cannot_read);
}

}  // namespace hoikit
