// Helpers around cv::FileStorage for io/'s YAML formats: writing to memory and then
// atomically to disk, and reading with errors that name the file and the key path
// ("cameras.left.camera_matrix"). FileStorage reports no line numbers for nodes, so
// YAML errors name keys; parse errors carry OpenCV's own line information.
// Internal to io/: the public headers of io/ do not include OpenCV.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <opencv2/core/persistence.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

// A name usable as a FileStorage key and a folder name: [A-Za-z_][A-Za-z0-9_-]*.
bool IsPlainName(std::string_view name);

// Builds a YAML document in memory; Commit() writes it atomically.
class YamlWriter {
 public:
  explicit YamlWriter(std::filesystem::path path);

  cv::FileStorage& fs() { return fs_; }
  const std::filesystem::path& path() const { return path_; }

  // A `# text` comment line.
  void Comment(const std::string& text);
  // `key: !!opencv-matrix` with dt d (CV_64F), row-major data. Every value must be
  // finite; a non-finite one is Error(kInternal) naming the file and `key`.
  void Matrix(const std::string& key, const Eigen::MatrixXd& matrix);
  // Error(kInternal) naming the file and `key` unless `value` is finite.
  void Double(const std::string& key, double value);
  // A string, always double-quoted and escaped, so that free text reads back exactly
  // (`fs << key << text` would start a structure for text beginning with '[' or '{').
  void String(const std::string& key, const std::string& value);

  // Writes the document to `path` atomically (WriteFileAtomic).
  void Commit();

 private:
  std::filesystem::path path_;
  cv::FileStorage fs_;
};

// An open YAML file: keeps the storage alive for the nodes read from it.
class YamlFile {
 public:
  // Opens `path`. A missing file is Error(kBadInput), an unreadable one Error(kIo)
  // (core/input_file.h); a file FileStorage cannot parse is Error(kBadInput) naming
  // the file with OpenCV's reason.
  explicit YamlFile(const std::filesystem::path& path);
  // Parses `text` (a whole YAML document as FileStorage reads it) read from `path`,
  // which errors name; for other tools' YAML that needs adapting first.
  static YamlFile FromText(const std::filesystem::path& path, const std::string& text);
  const std::string& path() const { return path_; }
  const cv::FileStorage& fs() const { return *fs_; }

 private:
  YamlFile() = default;
  std::string path_;
  std::unique_ptr<cv::FileStorage> fs_;
};

// A node together with the file and key path it came from, with typed, validated
// accessors. Every failure is Error(kBadInput) with where = {file, 0, key path}.
class YamlNode {
 public:
  YamlNode(cv::FileNode node, std::string file, std::string key_path);
  static YamlNode Root(const YamlFile& file);

  bool Has(const std::string& key) const;
  // The child at `key`; missing is an error.
  YamlNode Child(const std::string& key) const;
  // The map's keys in file order; not a map is an error.
  std::vector<std::string> Keys() const;

  // Scalars at `key`. Missing, the wrong type or (for doubles) not finite is an error.
  double Double(const std::string& key) const;
  int Int(const std::string& key) const;
  std::string String(const std::string& key) const;
  // A sequence of strings at `key` ("[ a, b ]").
  std::vector<std::string> Strings(const std::string& key) const;
  // A `!!opencv-matrix` at `key` of the given size (-1: any), values finite.
  Eigen::MatrixXd Matrix(const std::string& key, int rows, int cols) const;

  // "a.b.key" for a key below this node.
  std::string PathOf(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& what,
                         const std::string& hint = {}) const;

  const cv::FileNode& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }

 private:
  cv::FileNode Get(const std::string& key) const;  // missing -> Fail

  cv::FileNode node_;
  std::string file_;
  std::string key_path_;
};

}  // namespace hoikit
