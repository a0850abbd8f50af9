#include "hoikit/io/handover/hand_network_spec_json.h"

#include <string>

#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/handover/network_spec_fields.h"

namespace hoikit {

using nlohmann::json;

namespace {

int OptionalInteger(const json& object, const char* key, const ErrorLocation& where,
                    int fallback, int min, int max) {
  if (!object.contains(key)) return fallback;
  return static_cast<int>(JsonInteger(object[key], JsonKey(where, key), min, max));
}

std::vector<std::string> OutputNames(const json& value, const ErrorLocation& where) {
  if (value.is_string()) return {JsonString(value, where)};
  const json& names = JsonArray(value, where);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out.push_back(JsonString(names[i], JsonIndex(where, i)));
  }
  if (out.empty()) ThrowBadInput("must name at least one output", where);
  return out;
}

}  // namespace

HandNetworkSpec ReadHandNetworkSpec(const std::filesystem::path& path) {
  const ErrorLocation file(path.string());
  const json root =
      ParseJsonText(ReadWholeFile(path, "cannot read the model-spec"), file);
  OnlyKnownKeys(root, {"model", "input", "output"}, file);
  HandNetworkSpec spec;
  spec.source = path.string();
  const std::filesystem::path model =
      JsonString(JsonMember(root, "model", file), JsonKey(file, "model"));
  spec.model = model.is_absolute() ? model : path.parent_path() / model;

  const ErrorLocation in_at = JsonKey(file, "input");
  const json& in = JsonMember(root, "input", file);
  OnlyKnownKeys(in, {"width", "height", "channels", "mean", "std", "box_scale"}, in_at);
  const NetworkInputFields fields = ReadNetworkInputFields(in, in_at);
  spec.width = fields.width;
  spec.height = fields.height;
  spec.bgr = fields.bgr;
  spec.mean = fields.mean;
  spec.std = fields.std;
  if (in.contains("box_scale")) {
    spec.box_scale = JsonDouble(in["box_scale"], JsonKey(in_at, "box_scale"));
  }

  const ErrorLocation out_at = JsonKey(file, "output");
  const json& out = JsonMember(root, "output", file);
  OnlyKnownKeys(out,
                {"names", "size", "type", "pose_offset", "shape_offset", "shape_size",
                 "camera_offset", "hand_mean", "mirror_left", "keypoint_offset",
                 "keypoint_dims", "order", "coordinates"},
                out_at);
  if (out.contains("names"))
    spec.outputs = OutputNames(out["names"], JsonKey(out_at, "names"));
  spec.size = static_cast<int>(
      JsonInteger(JsonMember(out, "size", out_at), JsonKey(out_at, "size"), 1, 1 << 20));
  const bool mano = JsonOneOf(JsonMember(out, "type", out_at), JsonKey(out_at, "type"),
                              "mano", "keypoints") == "mano";
  spec.type = mano ? HandNetworkOutput::kMano : HandNetworkOutput::kKeypoints;
  const std::set<std::string> other =
      mano ? std::set<std::string>{"keypoint_offset", "keypoint_dims", "order",
                                   "coordinates"}
           : std::set<std::string>{"pose_offset",   "shape_offset", "shape_size",
                                   "camera_offset", "hand_mean",    "mirror_left"};
  for (const std::string& key : other) {
    if (out.contains(key)) {
      ThrowBadInput(
          std::string("not a key of a \"") + (mano ? "mano" : "keypoints") + "\" output",
          JsonKey(out_at, key));
    }
  }
  constexpr int kMax = 1 << 20;
  spec.pose_offset =
      OptionalInteger(out, "pose_offset", out_at, spec.pose_offset, 0, kMax);
  spec.shape_offset =
      OptionalInteger(out, "shape_offset", out_at, spec.shape_offset, 0, kMax);
  spec.shape_size = OptionalInteger(out, "shape_size", out_at, spec.shape_size, 0, 300);
  spec.camera_offset = OptionalInteger(out, "camera_offset", out_at, -1, 0, kMax);
  if (out.contains("hand_mean")) {
    spec.flat_hand_mean = JsonOneOf(out["hand_mean"], JsonKey(out_at, "hand_mean"),
                                    "flat", "added") == "flat";
  }
  if (out.contains("mirror_left")) {
    spec.mirror_left = JsonBool(out["mirror_left"], JsonKey(out_at, "mirror_left"));
  }
  spec.keypoint_offset =
      OptionalInteger(out, "keypoint_offset", out_at, spec.keypoint_offset, 0, kMax);
  spec.keypoint_dims =
      OptionalInteger(out, "keypoint_dims", out_at, spec.keypoint_dims, 2, 3);
  if (out.contains("order")) {
    spec.mano_order =
        JsonOneOf(out["order"], JsonKey(out_at, "order"), "mediapipe", "mano") == "mano";
  }
  if (out.contains("coordinates")) {
    spec.normalised = JsonOneOf(out["coordinates"], JsonKey(out_at, "coordinates"),
                                "normalised", "pixels") == "normalised";
  }
  spec.Check();  // the blocks within output.size, box_scale
  return spec;
}

}  // namespace hoikit
