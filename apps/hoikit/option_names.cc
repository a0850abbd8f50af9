#include "option_names.h"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace hoikit::cli {
namespace {

// Declared by SetsField: qualified field -> the options that set it (one per command).
std::multimap<std::string, const CLI::Option*, std::less<>>& Declared() {
  static std::multimap<std::string, const CLI::Option*, std::less<>> declared;
  return declared;
}

// Every option of `app` and of the subcommands it ran, recursively.
void CollectOptions(const CLI::App& app, std::vector<const CLI::Option*>* out) {
  for (const CLI::Option* option : app.get_options()) out->push_back(option);
  for (const CLI::App* sub : app.get_subcommands()) CollectOptions(*sub, out);
}

// "import.image_width" -> "image_width"; "scene_id.value_or(0)" -> "scene_id".
std::string_view PlainField(std::string_view field) {
  std::string_view plain = field;
  std::size_t start = 0;
  while (start < field.size()) {
    std::size_t dot = field.find('.', start);
    if (dot == std::string_view::npos) dot = field.size();
    const std::string_view part = field.substr(start, dot - start);
    if (part.find('(') == std::string_view::npos) plain = part;
    start = dot + 1;
  }
  return plain;
}

// The long names a flag setting `field` may have: "pad_m" -> pad-m, pad.
std::vector<std::string> FlagNames(std::string_view field) {
  std::string words(PlainField(field));
  for (char& c : words) c = c == '_' ? '-' : c;
  std::vector<std::string> names = {words};
  if (words.starts_with("num-")) names.push_back(words.substr(4));
  static constexpr std::array<std::string_view, 11> kSuffixes = {
      "-m", "-mm", "-cm", "-px", "-s", "-ms", "-rad", "-deg", "-kg", "-hz", "-fraction"};
  for (std::size_t i = 0, n = names.size(); i < n; ++i) {
    for (const std::string_view suffix : kSuffixes) {
      if (names[i].size() > suffix.size() && names[i].ends_with(suffix)) {
        names.push_back(names[i].substr(0, names[i].size() - suffix.size()));
      }
    }
  }
  return names;
}

}  // namespace

CLI::Option* SetsField(CLI::Option* option, std::string qualified_field) {
  Declared().emplace(std::move(qualified_field), option);
  return option;
}

std::string FlagForField(const CLI::App& app, std::string_view qualified_field) {
  std::vector<const CLI::Option*> options;
  CollectOptions(app, &options);
  const auto is_ours = [&options](const CLI::Option* option) {
    return std::find(options.begin(), options.end(), option) != options.end();
  };
  const auto [first, last] = Declared().equal_range(qualified_field);
  for (auto it = first; it != last; ++it) {
    if (is_ours(it->second)) return it->second->get_name();
  }
  const std::size_t colons = qualified_field.rfind("::");
  const std::string_view field =
      colons == std::string_view::npos ? qualified_field : qualified_field.substr(colons + 2);
  for (const std::string& name : FlagNames(field)) {
    for (const CLI::Option* option : options) {
      if (option->check_lname(name)) return option->get_name();
    }
  }
  return {};
}

}  // namespace hoikit::cli
