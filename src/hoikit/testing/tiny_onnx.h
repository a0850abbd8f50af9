// Tiny ONNX models that tests write themselves, in the protobuf wire format by hand (no
// onnx package needed): an input [1, C, H, W] named "input", flattened, and one Gemm per
// output, out = W x + b, so that a test knows every output value exactly (W zero: the
// outputs are the constants b). For the runners of users' networks
// (detect/keypoint_network.h, detect/hand_network.h).
// Header-only: the test that includes it links hoikit_testing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/testing/temp_dir.h"

namespace hoikit::testing {

// Protobuf wire format: a field key, varints, length-delimited fields.
class Proto {
 public:
  Proto& Varint(int field, std::uint64_t v) {
    Key(field, 0);
    Raw(v);
    return *this;
  }
  Proto& Bytes(int field, const std::string& bytes) {
    Key(field, 2);
    Raw(bytes.size());
    data_ += bytes;
    return *this;
  }
  Proto& Message(int field, const Proto& m) { return Bytes(field, m.data_); }
  const std::string& data() const { return data_; }

 private:
  void Key(int field, int wire) { Raw(static_cast<std::uint64_t>(field) << 3 | wire); }
  void Raw(std::uint64_t v) {
    do {
      data_ += static_cast<char>((v & 0x7f) | (v >= 0x80 ? 0x80 : 0));
      v >>= 7;
    } while (v != 0);
  }
  std::string data_;
};

// TensorProto of 32-bit floats.
inline Proto FloatTensor(const std::string& name, const std::vector<std::int64_t>& dims,
                         const std::vector<float>& values) {
  Proto t;
  for (std::int64_t d : dims) t.Varint(1, d);
  t.Varint(2, 1);  // FLOAT
  t.Bytes(8, name);
  t.Bytes(9,
          std::string(reinterpret_cast<const char*>(values.data()), 4 * values.size()));
  return t;
}

// ValueInfoProto of a float tensor.
inline Proto ValueInfo(const std::string& name, const std::vector<std::int64_t>& dims) {
  Proto shape;
  for (std::int64_t d : dims) shape.Message(1, Proto().Varint(1, d));
  return Proto().Bytes(1, name).Message(
      2, Proto().Message(1, Proto().Varint(1, 1).Message(2, shape)));
}

inline Proto IntAttribute(const std::string& name, std::int64_t value) {
  return Proto().Bytes(1, name).Varint(3, value).Varint(20, 2);  // type INT
}

struct AffineOutput {
  std::string name;
  std::vector<float> bias;     // the output's values when the weights are zero
  std::vector<float> weights;  // bias.size() x (C H W), row-major; empty: zeros
};

// Writes the model to `path` (opset 11) and returns the path.
inline std::filesystem::path WriteAffineOnnx(const std::filesystem::path& path,
                                             int channels, int height, int width,
                                             const std::vector<AffineOutput>& outputs) {
  const std::int64_t in = static_cast<std::int64_t>(channels) * height * width;
  Proto graph;
  graph.Message(1, Proto()
                       .Bytes(1, "input")
                       .Bytes(2, "flat")
                       .Bytes(3, "flatten")
                       .Bytes(4, "Flatten")
                       .Message(5, IntAttribute("axis", 1)));
  for (const AffineOutput& o : outputs) {
    const auto n = static_cast<std::int64_t>(o.bias.size());
    std::vector<float> w = o.weights;
    if (w.empty()) w.assign(static_cast<std::size_t>(n * in), 0.0f);
    graph.Message(1, Proto()
                         .Bytes(1, "flat")
                         .Bytes(1, o.name + "_w")
                         .Bytes(1, o.name + "_b")
                         .Bytes(2, o.name)
                         .Bytes(3, o.name + "_gemm")
                         .Bytes(4, "Gemm")
                         .Message(5, IntAttribute("transB", 1)));
    graph.Message(5, FloatTensor(o.name + "_w", {n, in}, w));
    graph.Message(5, FloatTensor(o.name + "_b", {n}, o.bias));
  }
  graph.Bytes(2, "tiny");
  graph.Message(11, ValueInfo("input", {1, channels, height, width}));
  for (const AffineOutput& o : outputs) {
    graph.Message(12, ValueInfo(o.name, {1, static_cast<std::int64_t>(o.bias.size())}));
  }
  Proto model;
  model.Varint(1, 7)
      .Bytes(2, "hoikit test")
      .Message(7, graph)
      .Message(8, Proto().Bytes(1, "").Varint(2, 11));
  WriteText(path, model.data());
  return path;
}

}  // namespace hoikit::testing
