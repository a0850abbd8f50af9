#include "hoikit/io/base/json_value.h"

#include <cmath>

namespace hoikit {

using nlohmann::json;

nlohmann::json ParseJsonText(std::string_view text, const ErrorLocation& where) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, out_of_range (overflow)
    ThrowBadInput(std::string("not valid JSON: ") + e.what(),
                  {where.file, where.line, where.field});
  }
}

ErrorLocation JsonKey(const ErrorLocation& where, const std::string& key) {
  return {where.file, where.line, where.field.empty() ? key : where.field + "." + key};
}

ErrorLocation JsonIndex(const ErrorLocation& where, std::size_t index) {
  return {where.file, where.line, where.field + "[" + std::to_string(index) + "]"};
}

const json& JsonObject(const json& value, const ErrorLocation& where) {
  if (!value.is_object()) ThrowBadInput("expected a JSON object", where);
  return value;
}

const json& JsonMember(const json& object, const std::string& key,
                       const ErrorLocation& where) {
  JsonObject(object, where);
  const auto it = object.find(key);
  if (it == object.end()) ThrowBadInput("missing", JsonKey(where, key));
  return *it;
}

const json& JsonArray(const json& value, const ErrorLocation& where, long size) {
  if (!value.is_array()) ThrowBadInput("expected a JSON array", where);
  if (size >= 0 && value.size() != static_cast<std::size_t>(size)) {
    ThrowBadInput("expected " + std::to_string(size) + " elements, found " +
                      std::to_string(value.size()),
                  where);
  }
  return value;
}

double JsonDouble(const json& value, const ErrorLocation& where) {
  if (!value.is_number()) {
    ThrowBadInput(std::string("expected a number, found ") + value.type_name(), where);
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) ThrowBadInput("not a finite number", where);
  return x;
}

std::int64_t JsonInteger(const json& value, const ErrorLocation& where,
                         std::int64_t min, std::int64_t max) {
  std::int64_t n = 0;
  if (value.is_number_unsigned()) {
    const std::uint64_t u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT64_MAX)) {
      ThrowBadInput("integer out of range", where);
    }
    n = static_cast<std::int64_t>(u);
  } else if (value.is_number_integer()) {
    n = value.get<std::int64_t>();
  } else {
    ThrowBadInput(std::string("expected an integer, found ") + value.type_name(), where);
  }
  if (n < min || n > max) {
    ThrowBadInput("integer outside [" + std::to_string(min) + ", " + std::to_string(max) +
                      "]",
                  where);
  }
  return n;
}

std::string JsonString(const json& value, const ErrorLocation& where) {
  if (!value.is_string()) {
    ThrowBadInput(std::string("expected a string, found ") + value.type_name(), where);
  }
  return value.get<std::string>();
}

bool JsonBool(const json& value, const ErrorLocation& where) {
  if (!value.is_boolean()) {
    ThrowBadInput(std::string("expected true or false, found ") + value.type_name(),
                  where);
  }
  return value.get<bool>();
}

}  // namespace hoikit
