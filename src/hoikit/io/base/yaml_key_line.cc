#include "hoikit/io/base/yaml_key_line.h"

#include <cstddef>
#include <exception>
#include <string>

#include "hoikit/io/base/whole_file.h"

namespace hoikit {

int YamlKeyLine(std::string_view text, std::string_view key_path) {
  if (key_path.empty()) return 0;
  std::size_t key_start = 0;          // the key looked for is key_path[key_start..)
  std::ptrdiff_t parent_indent = -1;  // indentation of the enclosing key found
  std::ptrdiff_t key_indent = 0;      // of the keys at this level; -1: the next line's
  int line_number = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string_view::npos || line[first] == '#' || line[first] == '%' ||
        line.substr(first).starts_with("---")) {
      continue;
    }
    const auto indent = static_cast<std::ptrdiff_t>(first);
    // A line back at (or left of) the enclosing key's indentation closes it.
    if (indent <= parent_indent) return 0;
    if (key_indent < 0) key_indent = indent;
    if (indent != key_indent) continue;  // deeper: inside a sibling
    const std::size_t dot = key_path.find('.', key_start);
    const std::string_view key =
        key_path.substr(key_start, dot == std::string_view::npos
                                       ? std::string_view::npos
                                       : dot - key_start);
    std::string_view rest = line.substr(first);
    if (!rest.starts_with(key)) continue;
    rest.remove_prefix(key.size());
    const std::size_t colon = rest.find_first_not_of(' ');
    if (colon == std::string_view::npos || rest[colon] != ':') continue;
    if (dot == std::string_view::npos) return line_number;
    key_start = dot + 1;
    parent_indent = indent;
    key_indent = -1;
  }
  return 0;
}

int YamlKeyLineInFile(const std::filesystem::path& path, std::string_view key_path) {
  try {
    return YamlKeyLine(ReadWholeFile(path), key_path);
  } catch (const std::exception&) {
    return 0;  // the line is a courtesy of the error message being built
  }
}

}  // namespace hoikit
