#include "hoikit/core/check.h"

#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace hoikit {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// `text` split at every `separator` outside parentheses.
std::vector<std::string_view> SplitTopLevel(std::string_view text,
                                            std::string_view separator) {
  std::vector<std::string_view> parts;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')') --depth;
    if (depth == 0 && text.substr(i, separator.size()) == separator) {
      parts.push_back(Trim(text.substr(start, i - start)));
      start = i + separator.size();
      i = start - 1;
    }
  }
  parts.push_back(Trim(text.substr(start)));
  return parts;
}

bool IsIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' ||
         c == ':';
}

// A number as people write it: "0.0" -> "0", "5.0" -> "5"; empty when `text` is not
// a number.
std::string NumberText(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return {};
  char out[32];
  std::snprintf(out, sizeof out, "%.15g", x);
  return out;
}

// `text` with every identifier named by `name` (numbers and std:: names kept, π for
// std::numbers::pi).
std::string NameIdentifiers(std::string_view text,
                            const std::function<std::string(std::string_view)>& name) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (!IsIdentifierChar(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && IsIdentifierChar(text[j])) ++j;
    const std::string_view word = text.substr(i, j - i);
    if (word == "std::numbers::pi") {
      out += "π";
    } else if (std::isdigit(static_cast<unsigned char>(word[0])) != 0) {
      const std::string number = NumberText(word);
      out += number.empty() ? std::string(word) : number;
    } else if (word.starts_with("std::")) {
      out += word;
    } else {
      out += name(word);
    }
    i = j;
  }
  return out;
}

struct Comparison {
  std::string_view symbol, words, flipped;  // flipped: the words with sides swapped
};

// Two-character operators first, so ">=" is not read as ">".
constexpr std::array<Comparison, 6> kComparisons = {{
    {">=", "at least", "at most"},
    {"<=", "at most", "at least"},
    {"==", "equal to", "equal to"},
    {"!=", "other than", "other than"},
    {">", "greater than", "less than"},
    {"<", "less than", "greater than"},
}};

// One term of a conjunction in words, about `field`.
std::string TermInWords(std::string_view term, std::string_view field,
                        const std::function<std::string(std::string_view)>& name) {
  if (term.starts_with("std::isfinite(") && term.ends_with(")")) {
    const std::string_view inner = Trim(term.substr(14, term.size() - 15));
    return inner == field ? "finite" : name(inner) + " finite";
  }
  for (const Comparison& c : kComparisons) {
    int depth = 0;
    for (std::size_t i = 0; i + c.symbol.size() <= term.size(); ++i) {
      if (term[i] == '(') ++depth;
      if (term[i] == ')') --depth;
      if (depth != 0 || term.substr(i, c.symbol.size()) != c.symbol) continue;
      // Not part of a longer operator (">" inside ">=", "<" inside "<=").
      if (c.symbol.size() == 1 && i + 1 < term.size() && term[i + 1] == '=') continue;
      const std::string_view lhs = Trim(term.substr(0, i));
      const std::string_view rhs = Trim(term.substr(i + c.symbol.size()));
      if (lhs == field) return std::string(c.words) + " " + NameIdentifiers(rhs, name);
      if (rhs == field) return std::string(c.flipped) + " " + NameIdentifiers(lhs, name);
      return NameIdentifiers(lhs, name) + " " + std::string(c.words) + " " +
             NameIdentifiers(rhs, name);
    }
  }
  return NameIdentifiers(term, name);
}

}  // namespace

OptionError::OptionError(std::string options_name, std::string field, std::string value,
                         std::string constraint)
    : Error(ErrorKind::kUsage,
            options_name + "::" + field + " = " + value +
                ". Violated constraint: " + constraint),
      options_name_(std::move(options_name)),
      field_(std::move(field)),
      value_(std::move(value)),
      constraint_(std::move(constraint)) {}

std::string OptionError::Requirement(const OptionNamer& name_of) const {
  return "must be " + ConstraintInWords(constraint_, field_, name_of) + ", got " + value_;
}

std::string ConstraintInWords(std::string_view constraint, std::string_view field,
                              const OptionNamer& name_of) {
  const auto name = [&name_of](std::string_view f) {
    std::string named = name_of ? name_of(f) : std::string();
    return named.empty() ? std::string(f) : named;
  };
  std::string out;
  for (const std::string_view term : SplitTopLevel(constraint, "&&")) {
    out += (out.empty() ? "" : " and ") + TermInWords(term, field, name);
  }
  return out;
}

}  // namespace hoikit
