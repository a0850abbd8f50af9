#include "hoikit/io/hands/hand_mesh_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

void ExpectSameArrays(const HandMeshArrays& a, const HandMeshArrays& b) {
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.left_shapedirs_fixed, b.left_shapedirs_fixed);
  EXPECT_EQ(a.template_vertices, b.template_vertices);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.joint_regressor, b.joint_regressor);
  EXPECT_EQ(a.skinning_weights, b.skinning_weights);
  EXPECT_EQ(a.parents, b.parents);
  EXPECT_EQ(a.shape_dirs, b.shape_dirs);
  EXPECT_EQ(a.pose_dirs, b.pose_dirs);
  EXPECT_EQ(a.pca_components, b.pca_components);
  EXPECT_EQ(a.pca_mean, b.pca_mean);
  EXPECT_EQ(a.tip_vertices, b.tip_vertices);
}

TEST(HandMeshFile, RoundTripsEveryArrayExactly) {
  for (const HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    HandMeshArrays arrays = StandInHandArrays(side);
    arrays.origin = side == HandSide::kLeft ? HandMeshOrigin::kMano : arrays.origin;
    arrays.left_shapedirs_fixed = side == HandSide::kLeft;
    const testing::TempDir dir;
    WriteHandMeshFile(dir / "model.hkm", arrays);
    ExpectSameArrays(ReadHandMeshFile(dir / "model.hkm"), arrays);
  }
}

// A file written field by field from this test's reading of the format (header, then
// name, type, dimensions, values per array), to make files the writer would refuse.
class RawFile {
 public:
  explicit RawFile(const HandMeshArrays& a) {
    const std::uint64_t v = a.num_vertices();
    Add("v_template", 1, {v, 3}, a.template_vertices.data());
    Add("faces", 2, {static_cast<std::uint64_t>(a.num_faces()), 3}, a.faces.data());
    Add("J_regressor", 1, {16, v}, a.joint_regressor.data());
    Add("weights", 1, {v, 16}, a.skinning_weights.data());
    Add("parents", 2, {16}, a.parents.data());
    Add("shapedirs", 1, {v, 3, 10}, a.shape_dirs.data());
    Add("posedirs", 3, {v, 3, 135}, a.pose_dirs.data());
    Add("hands_components", 1, {45, 45}, a.pca_components.data());
    Add("hands_mean", 1, {45}, a.pca_mean.data());
    Add("tip_vertices", 2, {5}, a.tip_vertices.data());
  }
  struct Array {
    std::string name;
    std::uint8_t type;
    std::vector<std::uint64_t> dims;
    std::string values;
  };
  void Add(const std::string& name, std::uint8_t type, std::vector<std::uint64_t> dims,
           const void* data) {
    std::uint64_t n = type == 1 ? 8 : 4;  // 1 float64, 2 int32, 3 float32
    for (auto d : dims) n *= d;
    arrays.push_back(
        {name, type, std::move(dims), std::string(static_cast<const char*>(data), n)});
  }
  Array& Get(const std::string& name) {
    for (Array& a : arrays) {
      if (a.name == name) return a;
    }
    throw std::logic_error("no array " + name);
  }
  std::string Bytes(std::uint32_t version = 1, std::uint32_t flags = 0) const {
    std::string b = "HOIKITHM";
    const auto u32 = [&](std::uint32_t x) {
      b.append(reinterpret_cast<const char*>(&x), 4);
    };
    u32(version);
    u32(flags);
    u32(static_cast<std::uint32_t>(arrays.size()));
    u32(4);
    b += "test";
    for (const Array& a : arrays) {
      b += static_cast<char>(a.name.size());
      b += a.name;
      b += static_cast<char>(a.type);
      b += static_cast<char>(a.dims.size());
      for (auto d : a.dims) u32(static_cast<std::uint32_t>(d));
      b += a.values;
    }
    return b;
  }
  std::vector<Array> arrays;
};

std::string DecodeError(const std::string& bytes) {
  return testing::ErrorMessage([&] { DecodeHandMeshFile(bytes, "bad.hkm"); });
}

TEST(HandMeshFile, ReadsWhatTheFormatDescriptionSays) {
  const HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  const HandMeshArrays read = DecodeHandMeshFile(RawFile(arrays).Bytes(), "raw.hkm");
  EXPECT_EQ(read.description, "test");
  EXPECT_EQ(read.pose_dirs, arrays.pose_dirs);
  EXPECT_EQ(EncodeHandMeshFile(read).size(), RawFile(arrays).Bytes().size());
}

// Files written before posedirs became float32 hold them as float64: read rounded.
TEST(HandMeshFile, ReadsFloat64PosedirsRoundedToFloat32) {
  const HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  RawFile raw(arrays);
  RawFile::Array& posedirs = raw.Get("posedirs");
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> wide =
      arrays.pose_dirs.cast<double>();
  wide.array() += 1e-12;  // float64 values between floats
  posedirs.type = 1;
  posedirs.values.assign(reinterpret_cast<const char*>(wide.data()), 8 * wide.size());
  const HandMeshArrays read = DecodeHandMeshFile(raw.Bytes(), "old.hkm");
  EXPECT_EQ(read.pose_dirs, wide.cast<float>());
  posedirs.type = 2;
  EXPECT_NE(DecodeError(raw.Bytes()).find("posedirs: type 2, expected 3 (float32)"),
            std::string::npos);
}

TEST(HandMeshFile, RefusesFilesThatAreNotHandModels) {
  EXPECT_NE(DecodeError("").find("bad.hkm"), std::string::npos);
  EXPECT_NE(DecodeError("").find("ends at byte 0 inside the magic bytes"),
            std::string::npos);
  const std::string pickle = DecodeError(std::string("\x80\x02}q\x00(U\x01x", 10));
  EXPECT_NE(pickle.find("not a hoikit hand mesh model"), std::string::npos);
  EXPECT_NE(pickle.find("hoikit hand-model import"), std::string::npos);
  const RawFile raw(StandInHandArrays(HandSide::kRight));
  EXPECT_NE(DecodeError(raw.Bytes(2)).find("format version 2 is not supported"),
            std::string::npos);
  EXPECT_NE(DecodeError(raw.Bytes(1, 8)).find("unknown flags 8"), std::string::npos);
  const std::string bytes = raw.Bytes();
  EXPECT_NE(DecodeError(bytes.substr(0, bytes.size() - 3))
                .find("tip_vertices: the file ends at byte"),
            std::string::npos);
  EXPECT_NE(DecodeError(bytes + "x").find("trailing bytes"), std::string::npos);
}

TEST(HandMeshFile, NamesTheArrayWhoseSizeDoesNotAgree) {
  const HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  {
    RawFile raw(arrays);
    RawFile::Array& posedirs = raw.Get("posedirs");
    posedirs.dims = {413, 3, 130};
    posedirs.values.resize(413 * 3 * 130 * 4);
    const std::string message = DecodeError(raw.Bytes());
    EXPECT_NE(message.find("bad.hkm"), std::string::npos);
    EXPECT_NE(message.find("posedirs: 413 x 3 x 130, expected 413 x 3 x 135"),
              std::string::npos)
        << message;
  }
  {
    RawFile raw(arrays);
    RawFile::Array& weights = raw.Get("weights");
    weights.dims = {412, 16};
    weights.values.resize(412 * 16 * 8);
    EXPECT_NE(DecodeError(raw.Bytes()).find("weights: 412 x 16, expected 413 x 16"),
              std::string::npos);
  }
  {
    RawFile raw(arrays);
    raw.arrays.pop_back();
    EXPECT_NE(DecodeError(raw.Bytes()).find("tip_vertices: the array is missing"),
              std::string::npos);
    raw.arrays.push_back(raw.arrays.front());
    EXPECT_NE(DecodeError(raw.Bytes()).find("v_template: the array appears twice"),
              std::string::npos);
    raw.arrays.back().name = "betas";
    EXPECT_NE(DecodeError(raw.Bytes()).find("betas: unknown array"), std::string::npos);
  }
  {
    RawFile raw(arrays);
    raw.Get("hands_mean").type = 2;
    EXPECT_NE(DecodeError(raw.Bytes()).find("hands_mean: type 2, expected 1 (float64)"),
              std::string::npos);
  }
}

TEST(HandMeshFile, RefusesValuesOutOfRange) {
  HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  arrays.faces(1, 3) = 999;
  EXPECT_NE(DecodeError(RawFile(arrays).Bytes()).find("face 3 names vertex 999"),
            std::string::npos);
  arrays = StandInHandArrays(HandSide::kRight);
  arrays.parents[4] = 3;
  EXPECT_NE(DecodeError(RawFile(arrays).Bytes())
                .find("parents: joint 4 (middle1) has parent 3"),
            std::string::npos);
  arrays = StandInHandArrays(HandSide::kRight);
  arrays.shape_dirs(5, 2) = std::numeric_limits<double>::quiet_NaN();
  const std::string nan = DecodeError(RawFile(arrays).Bytes());
  EXPECT_NE(nan.find("shapedirs: has a value that is not finite"), std::string::npos);
  // The writer refuses what the reader would.
  EXPECT_NE(testing::ErrorMessage([&] { EncodeHandMeshFile(arrays); }).find("shapedirs"),
            std::string::npos);
}

TEST(HandMeshFile, AMissingFileIsBadInputNamingIt) {
  const std::string message = testing::ErrorMessage(
      [] { ReadHandMeshFile("/nonexistent/right.hkm"); }, ErrorKind::kBadInput);
  EXPECT_NE(message.find("/nonexistent/right.hkm"), std::string::npos);
  EXPECT_NE(message.find("hand-model make-standin"), std::string::npos);
}

}  // namespace
}  // namespace hoikit
