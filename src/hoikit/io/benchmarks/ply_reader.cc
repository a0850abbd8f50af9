#include "hoikit/io/benchmarks/ply_reader.h"

#include <cstring>
#include <sstream>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"

namespace hoikit {
namespace {

enum class Type { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

bool ParseType(const std::string& s, Type* t) {
  static const std::pair<const char*, Type> kNames[] = {
      {"char", Type::kI8},    {"int8", Type::kI8},     {"uchar", Type::kU8},
      {"uint8", Type::kU8},   {"short", Type::kI16},   {"int16", Type::kI16},
      {"ushort", Type::kU16}, {"uint16", Type::kU16},  {"int", Type::kI32},
      {"int32", Type::kI32},  {"uint", Type::kU32},    {"uint32", Type::kU32},
      {"float", Type::kF32},  {"float32", Type::kF32}, {"double", Type::kF64},
      {"float64", Type::kF64}};
  for (const auto& [name, type] : kNames) {
    if (s == name) {
      *t = type;
      return true;
    }
  }
  return false;
}

int Size(Type t) {
  switch (t) {
    case Type::kI8:
    case Type::kU8:
      return 1;
    case Type::kI16:
    case Type::kU16:
      return 2;
    case Type::kI32:
    case Type::kU32:
    case Type::kF32:
      return 4;
    case Type::kF64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Type type = Type::kF32;
  bool is_list = false;
  Type count_type = Type::kU8;
};

struct Element {
  std::string name;
  long count = 0;
  std::vector<Property> properties;
};

// Reads values in ASCII or binary little-endian from one buffer.
class Reader {
 public:
  Reader(const std::string& data, std::size_t pos, bool binary, const std::string& path)
      : data_(data), pos_(pos), binary_(binary), path_(path) {}

  double Read(Type t) {
    if (!binary_) {
      while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_])))
        ++pos_;
      const char* begin = data_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin)
        ThrowBadInput("truncated or malformed element data", ErrorLocation(path_));
      pos_ += static_cast<std::size_t>(end - begin);
      return v;
    }
    const int n = Size(t);
    if (pos_ + n > data_.size())
      ThrowBadInput("truncated binary data", ErrorLocation(path_));
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    switch (t) {
      case Type::kI8:
        return static_cast<std::int8_t>(b[0]);
      case Type::kU8:
        return b[0];
      case Type::kI16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::kU16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::kI32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kU32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kF32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kF64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0.0;
  }

 private:
  const std::string& data_;
  std::size_t pos_;
  bool binary_;
  const std::string& path_;
};

// A list length or vertex index read as a double: an integer in [0, 2^31).
int ListIndex(double value, const std::string& path, const std::string& element) {
  if (!(value >= 0.0 && value < 2147483648.0)) {
    ThrowBadInput("a list length or index of element '" + element +
                      "' is negative or too large",
                  ErrorLocation(path));
  }
  return static_cast<int>(value);
}

}  // namespace

TriangleMesh ReadPly(const std::string& path, double scale) {
  const std::string data = ReadNonEmptyFile(path);
  std::size_t pos = 0;
  auto next_line = [&](std::string* line) {
    const std::size_t end = data.find('\n', pos);
    if (end == std::string::npos) return false;
    *line = data.substr(pos, end - pos);
    if (!line->empty() && line->back() == '\r') line->pop_back();
    pos = end + 1;
    return true;
  };
  std::string line;
  if (!next_line(&line) || line != "ply")
    ThrowBadInput("not a PLY file", ErrorLocation(path, 1));
  bool binary = false;
  std::vector<Element> elements;
  for (int line_no = 2;; ++line_no) {
    if (!next_line(&line)) ThrowBadInput("no end_header", ErrorLocation(path, line_no));
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "end_header") break;
    if (word == "format") {
      std::string format;
      in >> format;
      if (format == "binary_little_endian") {
        binary = true;
      } else if (format != "ascii") {
        ThrowBadInput("unsupported PLY format '" + format + "'",
                      ErrorLocation(path, line_no),
                      "convert it to ascii or binary_little_endian");
      }
    } else if (word == "element") {
      Element e;
      in >> e.name >> e.count;
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty())
        ThrowBadInput("property before element", ErrorLocation(path, line_no));
      Property p;
      std::string type;
      in >> type;
      if (type == "list") {
        std::string count_type, item_type;
        in >> count_type >> item_type >> p.name;
        p.is_list = true;
        if (!ParseType(count_type, &p.count_type) || !ParseType(item_type, &p.type)) {
          ThrowBadInput("unknown property type", ErrorLocation(path, line_no));
        }
      } else {
        in >> p.name;
        if (!ParseType(type, &p.type)) {
          ThrowBadInput("unknown property type '" + type + "'",
                        ErrorLocation(path, line_no));
        }
      }
      elements.back().properties.push_back(p);
    }
  }
  for (const Element& e : elements) {
    // Every element takes at least a byte: a larger count is a corrupt header (and
    // would allocate without bound).
    if (e.count < 0 || static_cast<std::size_t>(e.count) > data.size()) {
      ThrowBadInput("element '" + e.name + "' count " + std::to_string(e.count) +
                        " exceeds the file's size",
                    ErrorLocation(path));
    }
  }
  Reader reader(data, pos, binary, path);
  TriangleMesh mesh;
  std::vector<Eigen::Vector3i> faces;
  for (const Element& e : elements) {
    if (e.name == "vertex") mesh.vertices.resize(3, e.count);
    for (long i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (p.is_list) {
          const int n = ListIndex(reader.Read(p.count_type), path, e.name);
          if (static_cast<std::size_t>(n) > data.size()) {
            ThrowBadInput("a list of element '" + e.name + "' is longer than the file",
                          ErrorLocation(path));
          }
          std::vector<int> idx(n);
          for (int k = 0; k < n; ++k) idx[k] = ListIndex(reader.Read(p.type), path, e.name);
          if (e.name == "face" &&
              (p.name == "vertex_indices" || p.name == "vertex_index")) {
            for (int k = 1; k + 1 < n; ++k)
              faces.emplace_back(idx[0], idx[k], idx[k + 1]);
          }
          continue;
        }
        const double v = reader.Read(p.type);
        if (e.name == "vertex") {
          if (p.name == "x") mesh.vertices(0, i) = v * scale;
          if (p.name == "y") mesh.vertices(1, i) = v * scale;
          if (p.name == "z") mesh.vertices(2, i) = v * scale;
        }
      }
    }
  }
  if (mesh.vertices.cols() == 0)
    ThrowBadInput("the PLY file has no vertices", ErrorLocation(path));
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (faces[f][k] < 0 || faces[f][k] >= mesh.vertices.cols()) {
        ThrowBadInput("face " + std::to_string(f) + " indexes vertex " +
                          std::to_string(faces[f][k]) + " of " +
                          std::to_string(mesh.vertices.cols()),
                      ErrorLocation(path));
      }
    }
    mesh.faces.col(static_cast<Eigen::Index>(f)) = faces[f];
  }
  return mesh;
}

}  // namespace hoikit
