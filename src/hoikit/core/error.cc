#include "hoikit/core/error.h"

#include <utility>

namespace hoikit {
namespace {

std::string Compose(const std::string& what, const ErrorLocation& where,
                    const std::string& hint) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    out += ": ";
  }
  if (!where.field.empty()) out += where.field + ": ";
  out += what;
  if (!hint.empty()) out += " (hint: " + hint + ")";
  return out;
}

}  // namespace

Error::Error(ErrorKind kind, std::string what, ErrorLocation where, std::string hint)
    : std::runtime_error(Compose(what, where, hint)),
      kind_(kind),
      message_(std::move(what)),
      where_(std::move(where)),
      hint_(std::move(hint)) {}

std::string FormatError(const Error& error) { return error.what(); }

void ThrowBadInput(std::string what, ErrorLocation where, std::string hint) {
  throw Error(ErrorKind::kBadInput, std::move(what), std::move(where), std::move(hint));
}

void ThrowUsage(std::string what, std::string hint) {
  throw Error(ErrorKind::kUsage, std::move(what), {}, std::move(hint));
}

void ThrowIo(std::string what, ErrorLocation where, std::string hint) {
  throw Error(ErrorKind::kIo, std::move(what), std::move(where), std::move(hint));
}

}  // namespace hoikit
