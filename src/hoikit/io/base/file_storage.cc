#include "hoikit/io/base/file_storage.h"

#include <cmath>
#include <exception>
#include <fstream>
#include <string>
#include <opencv2/core.hpp>
#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {
namespace {

[[noreturn]] void ThrowInternal(const std::string& what, ErrorLocation where) {
  throw Error(ErrorKind::kInternal, what, std::move(where));
}

std::string NodeTypeName(const cv::FileNode& node) {
  if (node.isNone()) return "nothing";
  if (node.isInt()) return "an integer";
  if (node.isReal()) return "a real number";
  if (node.isString()) return "a string";
  if (node.isMap()) return "a map";
  if (node.isSeq()) return "a sequence";
  return "an unknown node";
}

}  // namespace

bool IsPlainName(std::string_view name) {
  if (name.empty()) return false;
  const auto alpha = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  if (!alpha(name[0])) return false;
  for (char c : name) {
    if (!alpha(c) && !(c >= '0' && c <= '9') && c != '-') return false;
  }
  return true;
}

YamlWriter::YamlWriter(std::filesystem::path path)
    : path_(std::move(path)),
      fs_(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                       cv::FileStorage::FORMAT_YAML) {}

void YamlWriter::Comment(const std::string& text) { fs_.writeComment(text); }

void YamlWriter::Matrix(const std::string& key, const Eigen::MatrixXd& matrix) {
  cv::Mat mat(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), CV_64F);
  for (int r = 0; r < mat.rows; ++r) {
    for (int c = 0; c < mat.cols; ++c) {
      const double v = matrix(r, c);
      if (!std::isfinite(v)) {
        ThrowInternal("refusing to write a non-finite value (row " + std::to_string(r) +
                          ", column " + std::to_string(c) + ")",
                      {path_.string(), 0, key});
      }
      mat.at<double>(r, c) = v;
    }
  }
  fs_ << key << mat;
}

void YamlWriter::Double(const std::string& key, double value) {
  if (!std::isfinite(value)) {
    ThrowInternal("refusing to write a non-finite value", {path_.string(), 0, key});
  }
  fs_ << key << value;
}

void YamlWriter::String(const std::string& key, const std::string& value) {
  // FileStorage writes a value that starts and ends with the same quote as it is; the
  // reader then strips the quotes and undoes these escapes.
  std::string quoted = "\"";
  for (char c : value) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\r':
        quoted += "\\r";
        break;
      case '\t':
        quoted += "\\t";
        break;
      default:
        quoted += c;
    }
  }
  quoted += '"';
  fs_.write(key, quoted);
}

void YamlWriter::Commit() { WriteFileAtomic(path_, fs_.releaseAndGetString()); }

YamlFile::YamlFile(const std::filesystem::path& path) : path_(path.string()) {
  RequireInputFile(path);
  try {
    fs_ = std::make_unique<cv::FileStorage>(
        path_, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    ThrowBadInput(
        "not a valid OpenCV YAML file: " + e.err, {path_},
        "the file must start with '%YAML:1.0' and follow cv::FileStorage's YAML");
  } catch (const std::exception& e) {
    // OpenCV's parser lets the standard library's exceptions through: a matrix `dt`
    // of many thousand type letters ends in std::length_error (fuzzing found it).
    ThrowBadInput(
        std::string("not a valid OpenCV YAML file (its parser failed: ") + e.what() + ")",
        {path_}, "the file must start with '%YAML:1.0' and follow cv::FileStorage's YAML");
  }
  if (!fs_->isOpened()) {
    ThrowBadInput(
        "not a valid OpenCV YAML file", {path_},
        "the file must start with '%YAML:1.0' and follow cv::FileStorage's YAML");
  }
}

YamlFile YamlFile::FromText(const std::filesystem::path& path, const std::string& text) {
  YamlFile file;
  file.path_ = path.string();
  try {
    file.fs_ = std::make_unique<cv::FileStorage>(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    ThrowBadInput("not a valid YAML file: " + e.err, {file.path_});
  } catch (const std::exception& e) {  // as in the constructor
    ThrowBadInput(std::string("not a valid YAML file (its parser failed: ") + e.what() + ")",
                  {file.path_});
  }
  if (!file.fs_->isOpened()) ThrowBadInput("not a valid YAML file", {file.path_});
  return file;
}

YamlNode::YamlNode(cv::FileNode node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

YamlNode YamlNode::Root(const YamlFile& file) {
  return YamlNode(file.fs().root(), file.path(), "");
}

std::string YamlNode::PathOf(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void YamlNode::Fail(const std::string& key, const std::string& what,
                    const std::string& hint) const {
  ThrowBadInput(what, {file_, 0, key.empty() ? key_path_ : PathOf(key)}, hint);
}

bool YamlNode::Has(const std::string& key) const {
  return node_.isMap() && !node_[key].isNone();
}

cv::FileNode YamlNode::Get(const std::string& key) const {
  if (!node_.isMap()) Fail("", "expected a map, found " + NodeTypeName(node_));
  cv::FileNode child = node_[key];
  if (child.isNone()) Fail(key, "missing key");
  return child;
}

YamlNode YamlNode::Child(const std::string& key) const {
  return YamlNode(Get(key), file_, PathOf(key));
}

std::vector<std::string> YamlNode::Keys() const {
  if (!node_.isMap()) Fail("", "expected a map, found " + NodeTypeName(node_));
  std::vector<std::string> keys;
  for (const cv::String& k : node_.keys()) keys.emplace_back(k);
  return keys;
}

double YamlNode::Double(const std::string& key) const {
  const cv::FileNode n = Get(key);
  if (!n.isInt() && !n.isReal()) {
    Fail(key, "expected a number, found " + NodeTypeName(n));
  }
  const double v = n.real();
  if (!std::isfinite(v)) Fail(key, "value is not finite");
  return v;
}

int YamlNode::Int(const std::string& key) const {
  const cv::FileNode n = Get(key);
  if (!n.isInt()) Fail(key, "expected an integer, found " + NodeTypeName(n));
  return static_cast<int>(n);
}

std::string YamlNode::String(const std::string& key) const {
  const cv::FileNode n = Get(key);
  if (!n.isString()) Fail(key, "expected a string, found " + NodeTypeName(n));
  return n.string();
}

std::vector<std::string> YamlNode::Strings(const std::string& key) const {
  const cv::FileNode n = Get(key);
  if (!n.isSeq())
    Fail(key, "expected a sequence [ a, b, ... ], found " + NodeTypeName(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const cv::FileNode e = n[static_cast<int>(i)];
    if (!e.isString()) {
      Fail(key, "element " + std::to_string(i) + " is " + NodeTypeName(e) +
                    ", expected a string");
    }
    out.push_back(e.string());
  }
  return out;
}

Eigen::MatrixXd YamlNode::Matrix(const std::string& key, int rows, int cols) const {
  const YamlNode m = Child(key);
  const std::string hint =
      "write it as !!opencv-matrix with rows, cols, dt and data (row-major)";
  if (!m.node_.isMap())
    Fail(key, "expected an !!opencv-matrix, found " + NodeTypeName(m.node_), hint);
  const int r = m.Int("rows");
  const int c = m.Int("cols");
  if (r <= 0 || c <= 0) Fail(key, "rows and cols must be positive", hint);
  if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols)) {
    Fail(key, "expected a " + std::to_string(rows < 0 ? r : rows) + "x" +
                  std::to_string(cols < 0 ? c : cols) + " matrix, found " +
                  std::to_string(r) + "x" + std::to_string(c));
  }
  const std::string dt = m.String("dt");
  if (dt != "d" && dt != "f" && dt != "i") {
    Fail(key, "dt must be d (double), f or i, found '" + dt + "'", hint);
  }
  const cv::FileNode data = m.Get("data");
  if (!data.isSeq()) m.Fail("data", "expected a sequence of numbers", hint);
  if (static_cast<int>(data.size()) != r * c) {
    m.Fail("data", "expected " + std::to_string(r * c) + " values (" + std::to_string(r) +
                       "x" + std::to_string(c) + "), found " +
                       std::to_string(data.size()));
  }
  Eigen::MatrixXd out(r, c);
  for (int i = 0; i < r * c; ++i) {
    const cv::FileNode e = data[i];
    if (!e.isInt() && !e.isReal()) {
      m.Fail("data", "value " + std::to_string(i) + " is " + NodeTypeName(e) +
                         ", expected a number");
    }
    const double v = e.real();
    if (!std::isfinite(v)) {
      m.Fail("data", "value " + std::to_string(i) + " (row " + std::to_string(i / c) +
                         ", column " + std::to_string(i % c) + ") is not finite");
    }
    out(i / c, i % c) = v;
  }
  return out;
}

}  // namespace hoikit
