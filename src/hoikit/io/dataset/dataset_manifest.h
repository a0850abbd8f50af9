// The manifest of a learning dataset export, DIR/manifest.json (docs/dataset.md): what
// the export holds and the SHA-256 of every file in it, so that an export can be
// checked (`hoikit dataset check DIR`, or `sha256sum` from the listed digests) and
// extended with more sessions without copying again what has not changed.
//
//   {"format": "hoikit-dataset", "version": 1, "samples": 40,
//    "sessions": {"box1": {"source": "/data/box1", "samples": 20}, ...},
//    "files": {"index.jsonl": {"sha256": "9f86...", "bytes": 81234},
//              "box1/capture/step_000/left.png": {...}, ...}}
//
// Every path is relative to DIR with '/' separators; the manifest does not list itself.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "hoikit/io/dataset/file_sha256.h"

namespace hoikit {

struct DatasetSessionEntry {
  std::string source;  // the session folder it was exported from
  int samples = 0;
};

struct DatasetManifest {
  int samples = 0;
  std::map<std::string, DatasetSessionEntry> sessions;  // by name under DIR
  std::map<std::string, FileDigest> files;              // by path under DIR
};

inline constexpr int kDatasetFormatVersion = 1;

// Writes atomically (pretty-printed, keys sorted).
void WriteDatasetManifest(const std::filesystem::path& path, const DatasetManifest& m);
// Errors (kBadInput) name the file and key: not JSON, another format or a newer
// version, a digest that is not 64 hex digits, a path that leaves DIR (absolute, "..").
DatasetManifest ReadDatasetManifest(const std::filesystem::path& path);

}  // namespace hoikit
