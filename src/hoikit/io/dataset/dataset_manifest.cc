#include "hoikit/io/dataset/dataset_manifest.h"

#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

bool IsHexDigest(const std::string& s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

bool StaysInside(const std::string& relative) {
  const std::filesystem::path p(relative);
  if (relative.empty() || p.is_absolute()) return false;
  for (const auto& part : p) {
    if (part == "..") return false;
  }
  return true;
}

}  // namespace

void WriteDatasetManifest(const std::filesystem::path& path, const DatasetManifest& m) {
  nlohmann::json j;
  j["format"] = "hoikit-dataset";
  j["version"] = kDatasetFormatVersion;
  j["samples"] = m.samples;
  j["sessions"] = nlohmann::json::object();
  for (const auto& [name, s] : m.sessions) {
    j["sessions"][name] = {{"source", s.source}, {"samples", s.samples}};
  }
  j["files"] = nlohmann::json::object();
  for (const auto& [name, d] : m.files) {
    j["files"][name] = {{"sha256", d.sha256}, {"bytes", d.bytes}};
  }
  WriteFileAtomic(path, j.dump(1) + "\n");
}

DatasetManifest ReadDatasetManifest(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = nlohmann::json::parse(
      ReadWholeFile(path, "cannot read the dataset manifest"), nullptr, false);
  if (!j.is_object()) ThrowBadInput("not a JSON object", {file});
  DatasetManifest m;
  try {
    if (j.value("format", "") != "hoikit-dataset") {
      ThrowBadInput("not a hoikit dataset manifest", {file, 0, "format"});
    }
    const auto version = j.find("version");
    if (version == j.end() || !version->is_number_integer() ||
        version->get<int>() > kDatasetFormatVersion || version->get<int>() < 1) {
      ThrowBadInput("unknown version (this hoikit writes version " +
                        std::to_string(kDatasetFormatVersion) + ")",
                    {file, 0, "version"});
    }
    m.samples = j.at("samples").get<int>();
    for (const auto& [name, s] : j.at("sessions").items()) {
      if (!StaysInside(name))
        ThrowBadInput("not a name under DIR", {file, 0, "sessions." + name});
      m.sessions[name] = {s.at("source").get<std::string>(), s.at("samples").get<int>()};
    }
    for (const auto& [name, d] : j.at("files").items()) {
      const std::string key = "files." + name;
      if (!StaysInside(name)) ThrowBadInput("not a path under DIR", {file, 0, key});
      FileDigest digest{d.at("sha256").get<std::string>(),
                        d.at("bytes").get<std::uintmax_t>()};
      if (!IsHexDigest(digest.sha256)) {
        ThrowBadInput("sha256 is not 64 lowercase hex digits",
                      {file, 0, key + ".sha256"});
      }
      m.files[name] = digest;
    }
  } catch (const nlohmann::json::exception& e) {
    ThrowBadInput(std::string("malformed manifest: ") + e.what(), {file});
  }
  return m;
}

}  // namespace hoikit
