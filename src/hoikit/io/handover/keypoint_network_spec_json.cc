#include "hoikit/io/handover/keypoint_network_spec_json.h"

#include <string>

#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/handover/network_spec_fields.h"

namespace hoikit {

using nlohmann::json;

KeypointNetworkSpec ReadKeypointNetworkSpec(const std::filesystem::path& path) {
  const ErrorLocation file(path.string());
  const json root = ParseJsonText(ReadWholeFile(path, "cannot read the model-spec"), file);
  OnlyKnownKeys(root, {"input", "output"}, file);
  KeypointNetworkSpec spec;
  const ErrorLocation in_at = JsonKey(file, "input");
  const json& in = JsonMember(root, "input", file);
  OnlyKnownKeys(in, {"width", "height", "channels", "mean", "std"}, in_at);
  const NetworkInputFields fields = ReadNetworkInputFields(in, in_at);
  spec.width = fields.width;
  spec.height = fields.height;
  spec.bgr = fields.bgr;
  spec.mean = fields.mean;
  spec.std = fields.std;
  const ErrorLocation out_at = JsonKey(file, "output");
  const json& out = JsonMember(root, "output", file);
  OnlyKnownKeys(out, {"name", "keypoints", "confidences", "coordinates"}, out_at);
  if (out.contains("name")) spec.output = JsonString(out["name"], JsonKey(out_at, "name"));
  spec.keypoints = static_cast<int>(
      JsonInteger(JsonMember(out, "keypoints", out_at), JsonKey(out_at, "keypoints"), 1, 1000));
  if (out.contains("confidences")) {
    spec.confidences = JsonBool(out["confidences"], JsonKey(out_at, "confidences"));
  }
  if (out.contains("coordinates")) {
    spec.normalised = JsonOneOf(out["coordinates"], JsonKey(out_at, "coordinates"), "normalised",
                                "pixels") == "normalised";
  }
  return spec;
}

}  // namespace hoikit
