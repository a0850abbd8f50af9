#include "hoikit/io/handover/network_spec_fields.h"

#include "hoikit/io/base/json_value.h"

namespace hoikit {

using nlohmann::json;

void OnlyKnownKeys(const json& object, const std::set<std::string>& known,
                   const ErrorLocation& where) {
  for (const auto& [key, value] : JsonObject(object, where).items()) {
    if (!known.count(key)) ThrowBadInput("unknown key", JsonKey(where, key));
  }
}

std::array<double, 3> JsonTriple(const json& value, const ErrorLocation& where) {
  const json& a = JsonArray(value, where, 3);
  return {JsonDouble(a[0], JsonIndex(where, 0)), JsonDouble(a[1], JsonIndex(where, 1)),
          JsonDouble(a[2], JsonIndex(where, 2))};
}

std::string JsonOneOf(const json& value, const ErrorLocation& where, const std::string& a,
                      const std::string& b) {
  const std::string s = JsonString(value, where);
  if (s != a && s != b) ThrowBadInput("must be \"" + a + "\" or \"" + b + "\"", where);
  return s;
}

NetworkInputFields ReadNetworkInputFields(const json& in, const ErrorLocation& where) {
  NetworkInputFields f;
  f.width = static_cast<int>(
      JsonInteger(JsonMember(in, "width", where), JsonKey(where, "width"), 1, 4096));
  f.height = static_cast<int>(
      JsonInteger(JsonMember(in, "height", where), JsonKey(where, "height"), 1, 4096));
  if (in.contains("channels")) {
    f.bgr = JsonOneOf(in["channels"], JsonKey(where, "channels"), "rgb", "bgr") == "bgr";
  }
  if (in.contains("mean")) f.mean = JsonTriple(in["mean"], JsonKey(where, "mean"));
  if (in.contains("std")) {
    f.std = JsonTriple(in["std"], JsonKey(where, "std"));
    for (int c = 0; c < 3; ++c) {
      if (!(f.std[c] > 0.0))
        ThrowBadInput("must be positive", JsonIndex(JsonKey(where, "std"), c));
    }
  }
  return f;
}

}  // namespace hoikit
