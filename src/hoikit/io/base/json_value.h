// Typed reading of parsed JSON with hoikit's errors: every accessor checks the JSON
// type before converting, so that no nlohmann exception (parse_error, type_error,
// out_of_range, a number overflow such as 1e999) escapes a reader as an "internal
// error". Every failure is Error(kBadInput) at `where` = {file, line (0 for a whole
// file), key path such as "frames[3].frame"}.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "hoikit/core/error.h"

namespace hoikit {

// Parses one JSON value; malformed text or a number JSON's double cannot hold is an
// error naming where.file (and where.line) with nlohmann's byte position.
nlohmann::json ParseJsonText(std::string_view text, const ErrorLocation& where);

// `where` with its field extended by a key ("a" + "b" -> "a.b") or an index ("a[2]").
ErrorLocation JsonKey(const ErrorLocation& where, const std::string& key);
ErrorLocation JsonIndex(const ErrorLocation& where, std::size_t index);

// The member `key` of `object`; `object` not an object or `key` missing is an error
// naming where.field + key.
const nlohmann::json& JsonMember(const nlohmann::json& object, const std::string& key,
                                 const ErrorLocation& where);

// `value` must be an array (of `size` elements unless size < 0).
const nlohmann::json& JsonArray(const nlohmann::json& value, const ErrorLocation& where,
                                long size = -1);
// `value` must be an object.
const nlohmann::json& JsonObject(const nlohmann::json& value, const ErrorLocation& where);

// A finite number.
double JsonDouble(const nlohmann::json& value, const ErrorLocation& where);
// An integer in [min, max] (a number with a fraction, or out of range, is an error).
std::int64_t JsonInteger(const nlohmann::json& value, const ErrorLocation& where,
                         std::int64_t min = INT32_MIN, std::int64_t max = INT32_MAX);
std::string JsonString(const nlohmann::json& value, const ErrorLocation& where);
bool JsonBool(const nlohmann::json& value, const ErrorLocation& where);

}  // namespace hoikit
