#include "hoikit/io/hands/hand_mesh_file.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the .hkm reader and writer copy little-endian values as they are");
static_assert(sizeof(int) == 4 && sizeof(double) == 8);

constexpr std::uint8_t kFloat64 = 1, kInt32 = 2, kFloat32 = 3;

std::uint64_t ValueSize(std::uint8_t type) { return type == kFloat64 ? 8 : 4; }
std::string TypeText(std::uint8_t type) {
  return type == kFloat64 ? "1 (float64)" : type == kInt32 ? "2 (int32)" : "3 (float32)";
}
constexpr std::uint32_t kFlagLeft = 1, kFlagMano = 2, kFlagLeftFixed = 4;
constexpr std::uint32_t kKnownFlags = kFlagLeft | kFlagMano | kFlagLeftFixed;
constexpr std::uint32_t kMaxDescription = 65536;

struct ArraySpec {
  std::string_view name;
  std::uint8_t type;
};
constexpr ArraySpec kArrays[] = {
    {"v_template", kFloat64},  {"faces", kInt32},
    {"J_regressor", kFloat64}, {"weights", kFloat64},
    {"parents", kInt32},       {"shapedirs", kFloat64},
    {"posedirs", kFloat32},    {"hands_components", kFloat64},
    {"hands_mean", kFloat64},  {"tip_vertices", kInt32}};

std::string DimsText(const std::vector<std::uint64_t>& dims) {
  std::string text;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    text += (i ? " x " : "") + std::to_string(dims[i]);
  }
  return text;
}

class Encoder {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void U32(std::uint32_t v) { bytes_.append(reinterpret_cast<const char*>(&v), 4); }
  void Array(std::string_view name, std::uint8_t type,
             const std::vector<std::uint64_t>& dims, const void* data) {
    U8(static_cast<std::uint8_t>(name.size()));
    bytes_.append(name);
    U8(type);
    U8(static_cast<std::uint8_t>(dims.size()));
    std::uint64_t count = 1;
    for (std::uint64_t d : dims) {
      U32(static_cast<std::uint32_t>(d));
      count *= d;
    }
    bytes_.append(static_cast<const char*>(data), count * ValueSize(type));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

struct RawArray {
  std::uint8_t type = 0;
  std::vector<std::uint64_t> dims;
  std::string_view data;
};

class Decoder {
 public:
  Decoder(std::string_view bytes, const std::filesystem::path& path)
      : bytes_(bytes), path_(path.string()) {}

  [[noreturn]] void Fail(const std::string& what, const std::string& field = {},
                         std::string hint = {}) const {
    ThrowBadInput(what, ErrorLocation(path_, 0, field), std::move(hint));
  }
  std::string_view Take(std::uint64_t n, const std::string& what,
                        const std::string& field = {}) {
    if (n > bytes_.size() - offset_) {
      Fail("the file ends at byte " + std::to_string(bytes_.size()) + " inside " + what +
               " (truncated?)",
           field);
    }
    const std::string_view part = bytes_.substr(offset_, n);
    offset_ += n;
    return part;
  }
  std::uint8_t U8(const std::string& what, const std::string& field = {}) {
    return static_cast<std::uint8_t>(Take(1, what, field)[0]);
  }
  std::uint32_t U32(const std::string& what, const std::string& field = {}) {
    std::uint32_t v;
    std::memcpy(&v, Take(4, what, field).data(), 4);
    return v;
  }
  bool AtEnd() const { return offset_ == bytes_.size(); }
  std::uint64_t offset() const { return offset_; }

 private:
  std::string_view bytes_;
  std::string path_;
  std::uint64_t offset_ = 0;
};

// Copies a raw array's values into `out` (count values of type T).
template <typename T>
void CopyValues(const RawArray& raw, T* out) {
  std::memcpy(out, raw.data.data(), raw.data.size());
}

}  // namespace

std::string EncodeHandMeshFile(const HandMeshArrays& a) {
  if (const auto issue = FindHandMeshArraysIssue(a)) {
    ThrowBadInput("hand mesh model: " + issue->what, ErrorLocation({}, 0, issue->field));
  }
  const std::uint64_t v = a.num_vertices(), f = a.num_faces(), s = a.num_shape(),
                      c = a.num_pca_components();
  Encoder e;
  e.bytes().append(kHandMeshMagic);
  e.U32(kHandMeshFileVersion);
  e.U32((a.side == HandSide::kLeft ? kFlagLeft : 0) |
        (a.origin == HandMeshOrigin::kMano ? kFlagMano : 0) |
        (a.left_shapedirs_fixed ? kFlagLeftFixed : 0));
  e.U32(static_cast<std::uint32_t>(std::size(kArrays)));
  const std::string description = a.description.substr(0, kMaxDescription);
  e.U32(static_cast<std::uint32_t>(description.size()));
  e.bytes().append(description);
  e.Array("v_template", kFloat64, {v, 3}, a.template_vertices.data());
  e.Array("faces", kInt32, {f, 3}, a.faces.data());
  e.Array("J_regressor", kFloat64, {kMeshJoints, v}, a.joint_regressor.data());
  e.Array("weights", kFloat64, {v, kMeshJoints}, a.skinning_weights.data());
  e.Array("parents", kInt32, {kMeshJoints}, a.parents.data());
  e.Array("shapedirs", kFloat64, {v, 3, s}, a.shape_dirs.data());
  e.Array("posedirs", kFloat32, {v, 3, kMeshPoseFeatures}, a.pose_dirs.data());
  e.Array("hands_components", kFloat64, {c, kMeshHandPoseDims}, a.pca_components.data());
  e.Array("hands_mean", kFloat64, {kMeshHandPoseDims}, a.pca_mean.data());
  e.Array("tip_vertices", kInt32, {kMeshTips}, a.tip_vertices.data());
  return std::move(e.bytes());
}

HandMeshArrays DecodeHandMeshFile(std::string_view bytes,
                                  const std::filesystem::path& path) {
  Decoder d(bytes, path);
  const std::string_view magic = d.Take(kHandMeshMagic.size(), "the magic bytes");
  if (magic != kHandMeshMagic) {
    const bool pickle = !magic.empty() && static_cast<unsigned char>(magic[0]) == 0x80;
    d.Fail("not a hoikit hand mesh model (.hkm): it does not start with HOIKITHM", {},
           pickle ? "it looks like a Python pickle: convert a MANO file with `hoikit "
                    "hand-model import FILE.pkl --out FILE.hkm`"
                  : "");
  }
  const std::uint32_t version = d.U32("the version");
  if (version != kHandMeshFileVersion) {
    d.Fail("format version " + std::to_string(version) +
           " is not supported (this hoikit "
           "reads version " +
           std::to_string(kHandMeshFileVersion) + ")");
  }
  const std::uint32_t flags = d.U32("the flags");
  if (flags & ~kKnownFlags) d.Fail("unknown flags " + std::to_string(flags));
  const std::uint32_t count = d.U32("the number of arrays");
  const std::uint32_t description_size = d.U32("the description length");
  if (description_size > kMaxDescription) {
    d.Fail("a description of " + std::to_string(description_size) + " bytes (at most " +
           std::to_string(kMaxDescription) + ")");
  }
  HandMeshArrays a;
  a.description = std::string(d.Take(description_size, "the description"));
  a.side = flags & kFlagLeft ? HandSide::kLeft : HandSide::kRight;
  a.origin = flags & kFlagMano ? HandMeshOrigin::kMano : HandMeshOrigin::kStandIn;
  a.left_shapedirs_fixed = (flags & kFlagLeftFixed) != 0;

  std::map<std::string, RawArray, std::less<>> raw;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string which = "array " + std::to_string(i + 1);
    const std::string name(d.Take(d.U8(which + "'s name"), which + "'s name"));
    const ArraySpec* spec = nullptr;
    for (const ArraySpec& s : kArrays) spec = s.name == name ? &s : spec;
    if (spec == nullptr) d.Fail("unknown array", name);
    if (raw.count(name)) d.Fail("the array appears twice", name);
    RawArray r;
    r.type = d.U8("the type", name);
    // posedirs written as float64 (files from before they became float32) are read
    // rounded to float32, what an import makes of them today.
    const bool legacy_posedirs = name == "posedirs" && r.type == kFloat64;
    if (r.type != spec->type && !legacy_posedirs) {
      d.Fail("type " + std::to_string(r.type) + ", expected " + TypeText(spec->type),
             name);
    }
    const std::uint8_t ndim = d.U8("the number of dimensions", name);
    if (ndim < 1 || ndim > 3) d.Fail(std::to_string(ndim) + " dimensions", name);
    std::uint64_t values = 1;
    for (int k = 0; k < ndim; ++k) {
      r.dims.push_back(d.U32("the dimensions", name));
      if (r.dims.back() != 0 && values > (std::uint64_t{1} << 40) / r.dims.back()) {
        d.Fail("more than 2^40 values", name);  // and no overflow below
      }
      values *= r.dims.back();
    }
    const std::uint64_t size = values * ValueSize(r.type);
    r.data = d.Take(size, "the array (" + DimsText(r.dims) + ")", name);
    raw.emplace(name, std::move(r));
  }
  if (!d.AtEnd()) {
    d.Fail("trailing bytes after the last array, from byte " +
           std::to_string(d.offset()));
  }
  for (const ArraySpec& s : kArrays) {
    if (!raw.count(s.name)) d.Fail("the array is missing", std::string(s.name));
  }
  const RawArray& templ = raw.at("v_template");
  if (templ.dims.size() != 2 || templ.dims[1] != 3 || templ.dims[0] == 0) {
    d.Fail(DimsText(templ.dims) + ", expected V x 3", "v_template");
  }
  const std::uint64_t v = templ.dims[0];
  const auto expect = [&](const std::string& name, std::vector<std::uint64_t> want,
                          const std::string& layout) {
    const RawArray& r = raw.at(name);
    if (r.dims != want) {
      d.Fail(DimsText(r.dims) + ", expected " + DimsText(want) + " (" + layout +
                 ", V = " + std::to_string(v) + " from v_template)",
             name);
    }
  };
  const auto& faces = raw.at("faces");
  const auto& shapedirs = raw.at("shapedirs");
  const auto& components = raw.at("hands_components");
  const std::uint64_t f = faces.dims[0];
  const std::uint64_t s = shapedirs.dims.size() == 3 ? shapedirs.dims[2] : 0;
  const std::uint64_t c = components.dims[0];
  expect("faces", {f, 3}, "F x 3");
  expect("J_regressor", {kMeshJoints, v}, "16 joints x V");
  expect("weights", {v, kMeshJoints}, "V x 16 joints");
  expect("parents", {kMeshJoints}, "16 joints");
  expect("shapedirs", {v, 3, s}, "V x 3 x S");
  expect("posedirs", {v, 3, kMeshPoseFeatures}, "V x 3 x 135 = 9 (R - I) x 15 joints");
  expect("hands_components", {c, kMeshHandPoseDims}, "C x 45");
  expect("hands_mean", {kMeshHandPoseDims}, "45 = 3 x 15 joints");
  expect("tip_vertices", {kMeshTips}, "5 fingertips");

  a.template_vertices.resize(3, static_cast<Eigen::Index>(v));
  CopyValues(templ, a.template_vertices.data());
  a.faces.resize(3, static_cast<Eigen::Index>(f));
  CopyValues(faces, a.faces.data());
  a.joint_regressor.resize(kMeshJoints, static_cast<Eigen::Index>(v));
  CopyValues(raw.at("J_regressor"), a.joint_regressor.data());
  a.skinning_weights.resize(kMeshJoints, static_cast<Eigen::Index>(v));
  CopyValues(raw.at("weights"), a.skinning_weights.data());
  CopyValues(raw.at("parents"), a.parents.data());
  a.shape_dirs.resize(static_cast<Eigen::Index>(3 * v), static_cast<Eigen::Index>(s));
  CopyValues(shapedirs, a.shape_dirs.data());
  a.pose_dirs.resize(static_cast<Eigen::Index>(3 * v), kMeshPoseFeatures);
  const RawArray& posedirs = raw.at("posedirs");
  if (posedirs.type == kFloat64) {
    for (Eigen::Index i = 0; i < a.pose_dirs.size(); ++i) {
      double value;
      std::memcpy(&value, posedirs.data.data() + 8 * i, 8);
      a.pose_dirs.data()[i] = static_cast<float>(value);
    }
  } else {
    CopyValues(posedirs, a.pose_dirs.data());
  }
  a.pca_components.resize(static_cast<Eigen::Index>(c), kMeshHandPoseDims);
  CopyValues(components, a.pca_components.data());
  a.pca_mean.resize(kMeshHandPoseDims);
  CopyValues(raw.at("hands_mean"), a.pca_mean.data());
  CopyValues(raw.at("tip_vertices"), a.tip_vertices.data());
  if (const auto issue = FindHandMeshArraysIssue(a)) d.Fail(issue->what, issue->field);
  return a;
}

void WriteHandMeshFile(const std::filesystem::path& path, const HandMeshArrays& arrays) {
  WriteFileAtomic(path, EncodeHandMeshFile(arrays));
}

HandMeshArrays ReadHandMeshFile(const std::filesystem::path& path) {
  return DecodeHandMeshFile(
      ReadWholeFile(
          path, "cannot read the hand mesh model",
          "make one with `hoikit hand-model make-standin` or `hoikit hand-model "
          "import MANO_RIGHT.pkl`"),
      path);
}

}  // namespace hoikit
