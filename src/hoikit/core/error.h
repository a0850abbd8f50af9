// hoikit::Error: a user's mistake or bad data (missing file, malformed row, too few
// detections). It carries what went wrong, where (file, line, field) and what to do,
// and an exit-code category so the CLI can map it (DESIGN.md "Errors").
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace hoikit {

enum class ErrorKind {
  kUsage = 2,     // bad command line or option value
  kBadInput = 3,  // malformed or missing input data
  kIo = 4,        // device, file system or serial-port failure
  kInternal = 1,  // a bug: should not happen
};

// Where an error happened: any of the parts may be empty / zero.
struct ErrorLocation {
  ErrorLocation(std::string file = {}, int line = 0, std::string field = {})
      : file(std::move(file)), line(line), field(std::move(field)) {}

  std::string file;   // path of the file read or written
  int line = 0;       // 1-based line number, 0 when not applicable
  std::string field;  // column, key or option name
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string what, ErrorLocation where = {}, std::string hint = {});

  ErrorKind kind() const { return kind_; }
  const std::string& message() const { return message_; }
  const ErrorLocation& where() const { return where_; }
  const std::string& hint() const { return hint_; }
  int exit_code() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
  std::string message_;
  ErrorLocation where_;
  std::string hint_;
};

// One-line form: "file:line: field: what (hint: ...)".
std::string FormatError(const Error& error);

[[noreturn]] void ThrowBadInput(std::string what, ErrorLocation where = {},
                                std::string hint = {});
[[noreturn]] void ThrowUsage(std::string what, std::string hint = {});
[[noreturn]] void ThrowIo(std::string what, ErrorLocation where = {},
                          std::string hint = {});

}  // namespace hoikit
