// A request's body split into its fields (docs/protocol.md: `SEQ VERB [ARG ...]`,
// fields separated by one space) and the number syntax of the protocol. Fields are
// views into the received line: nothing is copied.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hoikit::firmware {

// A view of `size` bytes (not NUL-terminated).
struct Field {
  const char* data = nullptr;
  std::size_t size = 0;

  bool Equals(const char* text) const;
};

// The most arguments any request takes; a request with more is refused (ERR 4).
inline constexpr int kMaxArgs = 4;

struct Request {
  std::uint16_t seq = 0;  // 1-65535
  Field verb;
  Field args[kMaxArgs];
  int num_args = 0;         // at most kMaxArgs stored
  bool too_many_args = false;
};

// Splits `body` into a request. False when the body is not `SEQ VERB …`: SEQ not a
// decimal number in 1-65535, no verb, an empty field (two spaces, a leading or
// trailing space), or a byte outside printable ASCII (0x21-0x7E) in a field.
bool ParseRequest(const char* body, std::size_t size, Request* request);

// A decimal integer (optional '-' or '+', at most 10 digits) in [min, max].
bool ParseInt(const Field& field, std::int32_t min, std::int32_t max, std::int32_t* value);

// A decimal real, `[-+]digits[.digits]` with 1-9 integer digits and at most 6
// decimals, in [min, max]. No exponents, no "inf"/"nan", no locale.
bool ParseReal(const Field& field, double min, double max, double* value);

}  // namespace hoikit::firmware
