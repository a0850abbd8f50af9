#include "hoikit/io/handover/keypoint_network_spec_json.h"

#include <set>
#include <string>

#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

using nlohmann::json;

void OnlyKeys(const json& object, const std::set<std::string>& known, const ErrorLocation& where) {
  for (const auto& [key, value] : JsonObject(object, where).items()) {
    if (!known.count(key)) ThrowBadInput("unknown key", JsonKey(where, key));
  }
}

std::array<double, 3> Triple(const json& value, const ErrorLocation& where) {
  const json& a = JsonArray(value, where, 3);
  return {JsonDouble(a[0], JsonIndex(where, 0)), JsonDouble(a[1], JsonIndex(where, 1)),
          JsonDouble(a[2], JsonIndex(where, 2))};
}

std::string OneOf(const json& value, const ErrorLocation& where, const std::string& a,
                  const std::string& b) {
  const std::string s = JsonString(value, where);
  if (s != a && s != b) ThrowBadInput("must be \"" + a + "\" or \"" + b + "\"", where);
  return s;
}

}  // namespace

KeypointNetworkSpec ReadKeypointNetworkSpec(const std::filesystem::path& path) {
  const ErrorLocation file(path.string());
  const json root = ParseJsonText(ReadWholeFile(path, "cannot read the model-spec"), file);
  OnlyKeys(root, {"input", "output"}, file);
  KeypointNetworkSpec spec;
  const ErrorLocation in_at = JsonKey(file, "input");
  const json& in = JsonMember(root, "input", file);
  OnlyKeys(in, {"width", "height", "channels", "mean", "std"}, in_at);
  spec.width = static_cast<int>(JsonInteger(JsonMember(in, "width", in_at), JsonKey(in_at, "width"), 1, 4096));
  spec.height = static_cast<int>(JsonInteger(JsonMember(in, "height", in_at), JsonKey(in_at, "height"), 1, 4096));
  if (in.contains("channels")) {
    spec.bgr = OneOf(in["channels"], JsonKey(in_at, "channels"), "rgb", "bgr") == "bgr";
  }
  if (in.contains("mean")) spec.mean = Triple(in["mean"], JsonKey(in_at, "mean"));
  if (in.contains("std")) {
    spec.std = Triple(in["std"], JsonKey(in_at, "std"));
    for (int c = 0; c < 3; ++c) {
      if (!(spec.std[c] > 0.0)) ThrowBadInput("must be positive", JsonIndex(JsonKey(in_at, "std"), c));
    }
  }
  const ErrorLocation out_at = JsonKey(file, "output");
  const json& out = JsonMember(root, "output", file);
  OnlyKeys(out, {"name", "keypoints", "confidences", "coordinates"}, out_at);
  if (out.contains("name")) spec.output = JsonString(out["name"], JsonKey(out_at, "name"));
  spec.keypoints = static_cast<int>(
      JsonInteger(JsonMember(out, "keypoints", out_at), JsonKey(out_at, "keypoints"), 1, 1000));
  if (out.contains("confidences")) {
    spec.confidences = JsonBool(out["confidences"], JsonKey(out_at, "confidences"));
  }
  if (out.contains("coordinates")) {
    spec.normalised = OneOf(out["coordinates"], JsonKey(out_at, "coordinates"), "normalised",
                            "pixels") == "normalised";
  }
  return spec;
}

}  // namespace hoikit
