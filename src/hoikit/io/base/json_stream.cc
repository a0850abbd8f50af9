#include "hoikit/io/base/json_stream.h"

#include <simdjson.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hoikit/core/input_file.h"
#include "hoikit/io/base/json_value.h"

namespace hoikit {
namespace {

namespace od = simdjson::ondemand;

constexpr std::size_t kBlockBytes = std::size_t{1} << 22;  // 4 MiB
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the element scanner looks for; everything else (digits, signs, white space) is
// passed over by one table look-up per byte.
enum ByteClass : unsigned char { kPlain, kOpen, kClose, kComma, kQuote, kNonFinite };

struct ByteClasses {
  unsigned char of[256] = {};
  constexpr ByteClasses() {
    of[static_cast<unsigned char>('[')] = of[static_cast<unsigned char>('{')] = kOpen;
    of[static_cast<unsigned char>(']')] = of[static_cast<unsigned char>('}')] = kClose;
    of[static_cast<unsigned char>(',')] = kComma;
    of[static_cast<unsigned char>('"')] = kQuote;
    // The first letters of Python's NaN and Infinity (JSON's own literals are lower
    // case: true, false, null).
    of[static_cast<unsigned char>('N')] = of[static_cast<unsigned char>('I')] =
        kNonFinite;
  }
};
constexpr ByteClasses kClasses;

// Whether any of the eight bytes at `p` is >= 0x40 or a '"' (SWAR: a byte of
// x = word ^ "\"\"..." is zero where the word holds '"').
bool MayMatter(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, sizeof(word));
  constexpr std::uint64_t kOnes = 0x0101010101010101ULL, kHigh = 0x8080808080808080ULL;
  const std::uint64_t x = word ^ (kOnes * '"');
  const bool has_quote = ((x - kOnes) & ~x & kHigh) != 0;
  return has_quote || (word & 0xC0C0C0C0C0C0C0C0ULL) != 0;
}

bool IsSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

[[noreturn]] void Invalid(const std::string& reason, const ErrorLocation& where) {
  ThrowBadInput("not valid JSON: " + reason, where);
}

[[noreturn]] void Invalid(simdjson::error_code error, const ErrorLocation& where) {
  if (error == simdjson::NUMBER_ERROR) {
    Invalid("a malformed number, or one beyond a double's range", where);
  }
  Invalid(simdjson::error_message(error), where);
}

}  // namespace

void ReplacePythonNonFiniteTokens(std::string* text) {
  for (const char* token : {"-Infinity", "Infinity", "NaN"}) {
    const std::string t = token;
    for (std::size_t at = text->find(t); at != std::string::npos;
         at = text->find(t, at)) {
      text->replace(at, t.size(), "null");
    }
  }
}

struct JsonListStream::Impl {
  std::string path;
  std::ifstream in;
  std::size_t capacity = kBlockBytes;  // text bytes; SIMDJSON_PADDING more allocated
  std::unique_ptr<char[]> buffer{new char[kBlockBytes + simdjson::SIMDJSON_PADDING]};
  std::size_t begin = 0, end = 0;  // the unread text is buffer[begin, end)
  bool at_eof = false;
  bool started = false;
  std::vector<bool> first_in_list;  // per entered list: no element read yet
  od::parser parser;
  std::vector<double> coordinates;

  // Reads more text after `end` (moving the unread text to the buffer's start, and
  // growing the buffer when it is full of it); false at the end of the file.
  bool Refill() {
    if (at_eof) return false;
    if (begin > 0) {
      std::memmove(buffer.get(), buffer.get() + begin, end - begin);
      end -= begin;
      begin = 0;
    }
    if (end == capacity) {
      std::unique_ptr<char[]> larger(new char[2 * capacity + simdjson::SIMDJSON_PADDING]);
      std::memcpy(larger.get(), buffer.get(), end);
      buffer = std::move(larger);
      capacity *= 2;
    }
    in.read(buffer.get() + end, static_cast<std::streamsize>(capacity - end));
    if (in.bad()) ThrowIo("read failed", {path});
    const auto got = static_cast<std::size_t>(in.gcount());
    end += got;
    if (got == 0) at_eof = true;
    return got > 0;
  }

  std::size_t Offset(const char* p) const {
    return static_cast<std::size_t>(p - (buffer.get() + begin));
  }

  // Moves past white space; false at the end of the file.
  bool SkipSpace() {
    while (true) {
      while (begin < end && IsSpace(buffer[begin])) ++begin;
      if (begin < end) return true;
      if (!Refill()) return false;
    }
  }

  // The length of the element starting at `begin` (not white space): up to its closing
  // bracket, or up to the ',' or closing bracket after a scalar. Sets `non_finite` when
  // NaN or Infinity may be among its tokens.
  std::size_t ScanElement(bool* non_finite, const ErrorLocation& where) {
    std::size_t length = 0;
    int depth = 0;
    bool in_string = false, escaped = false;
    *non_finite = false;
    while (true) {
      if (begin + length == end && !Refill()) {
        if (depth == 0 && !in_string) return length;  // a scalar at the file's end
        Invalid("the file ends inside a value", where);
      }
      const char* p = buffer.get() + begin + length;
      const char* const stop = buffer.get() + end;
      for (; p < stop; ++p) {
        // Inside a list or object, outside strings, only bytes >= 0x40 (brackets,
        // braces, N, I, and also e/E) and '"' matter: eight bytes of digits, signs,
        // dots, commas and white space are passed over at once.
        while (depth > 0 && !in_string && stop - p >= 8 && !MayMatter(p)) p += 8;
        if (p == stop) break;
        const unsigned char c = static_cast<unsigned char>(*p);
        if (in_string) {
          if (escaped) {
            escaped = false;
          } else if (c == '\\') {
            escaped = true;
          } else if (c == '"') {
            in_string = false;
          }
          continue;
        }
        switch (kClasses.of[c]) {
          case kPlain:
            break;
          case kOpen:
            ++depth;
            break;
          case kClose:
            if (depth == 0) return Offset(p);
            if (--depth == 0) return Offset(p + 1);
            break;
          case kComma:
            if (depth == 0) return Offset(p);
            break;
          case kQuote:
            in_string = true;
            break;
          case kNonFinite:
            *non_finite = true;
            break;
        }
      }
      length = end - begin;
    }
  }

  Eigen::Matrix3Xd ParsePoints(const char* text, std::size_t length,
                               std::size_t allocated, const ErrorLocation& where) {
    od::document document;
    simdjson::error_code error = parser.iterate(text, length, allocated).get(document);
    if (error) Invalid(error, where);
    od::array list;
    error = document.get_array().get(list);
    if (error == simdjson::INCORRECT_TYPE) {
      ThrowBadInput("expected a list of [x, y, z]", where);
    }
    if (error) Invalid(error, where);
    coordinates.clear();
    std::size_t i = 0;
    for (auto point_result : list) {
      od::value point;
      error = point_result.get(point);
      if (error) Invalid(error, JsonIndex(where, i));
      od::array xyz;
      error = point.get_array().get(xyz);
      if (error == simdjson::INCORRECT_TYPE) {
        ThrowBadInput("expected [x, y, z]", JsonIndex(where, i));
      }
      if (error) Invalid(error, JsonIndex(where, i));
      int k = 0;
      for (auto coordinate_result : xyz) {
        od::value coordinate;
        error = coordinate_result.get(coordinate);
        if (error) Invalid(error, JsonIndex(where, i));
        if (k == 3) ThrowBadInput("expected [x, y, z]", JsonIndex(where, i));
        double x = 0.0;
        error = coordinate.get_double().get(x);
        if (error == simdjson::INCORRECT_TYPE) {
          bool is_null = false;
          if (coordinate.is_null().get(is_null) || !is_null) {
            ThrowBadInput("expected a number", JsonIndex(where, i));
          }
          x = kNaN;
        } else if (error) {
          Invalid(error, JsonIndex(where, i));
        }
        coordinates.push_back(x);
        ++k;
      }
      if (k != 3) ThrowBadInput("expected [x, y, z]", JsonIndex(where, i));
      ++i;
    }
    Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(i));
    if (i > 0) std::memcpy(points.data(), coordinates.data(), 3 * i * sizeof(double));
    return points;
  }
};

JsonListStream::JsonListStream(const std::string& path, const std::string& what)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->in.open(path, std::ios::binary);
  std::error_code error;
  if (!impl_->in || std::filesystem::is_directory(path, error)) {
    ThrowCannotRead(path, what, "check the path");
  }
}

JsonListStream::~JsonListStream() = default;

const std::string& JsonListStream::path() const { return impl_->path; }

bool JsonListStream::EnterList() {
  Impl& s = *impl_;
  if (!s.SkipSpace()) {
    if (!s.started) ThrowBadInput("the file is empty", ErrorLocation(s.path));
    Invalid("the file ends early", ErrorLocation(s.path));
  }
  s.started = true;
  if (s.buffer[s.begin] != '[') return false;
  ++s.begin;
  s.first_in_list.push_back(true);
  return true;
}

bool JsonListStream::NextElement(const ErrorLocation& where) {
  Impl& s = *impl_;
  if (s.first_in_list.empty()) throw std::logic_error("NextElement outside a list");
  if (!s.SkipSpace()) Invalid("the file ends inside a list", where);
  const bool first = s.first_in_list.back();
  if (!first && s.buffer[s.begin] == ',') {
    ++s.begin;
    if (!s.SkipSpace()) Invalid("the file ends inside a list", where);
    if (s.buffer[s.begin] == ']') Invalid("a ',' before ']'", where);
  } else if (s.buffer[s.begin] == ']') {
    ++s.begin;
    s.first_in_list.pop_back();
    return false;
  } else if (!first) {
    Invalid("expected ',' or ']' after an element", where);
  }
  s.first_in_list.back() = false;
  return true;
}

Eigen::Matrix3Xd JsonListStream::Points(const ErrorLocation& where) {
  Impl& s = *impl_;
  if (!s.SkipSpace()) Invalid("the file ends early", where);
  bool non_finite = false;
  const std::size_t length = s.ScanElement(&non_finite, where);
  if (length == 0) Invalid("a missing value", where);
  Eigen::Matrix3Xd points;
  if (!non_finite) {
    points = s.ParsePoints(s.buffer.get() + s.begin, length,
                           s.capacity + simdjson::SIMDJSON_PADDING - s.begin, where);
  } else {
    std::string text(s.buffer.get() + s.begin, length);
    ReplacePythonNonFiniteTokens(&text);
    const simdjson::padded_string padded(text);
    points = s.ParsePoints(padded.data(), padded.size(),
                           padded.size() + simdjson::SIMDJSON_PADDING, where);
  }
  s.begin += length;
  return points;
}

void JsonListStream::ExpectEnd() {
  if (impl_->SkipSpace()) {
    Invalid("text after the JSON value", ErrorLocation(impl_->path));
  }
}

}  // namespace hoikit
