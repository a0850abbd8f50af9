#include "hoikit/io/calibration/anipose_toml.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <map>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

std::string Array(const std::vector<double>& values) {
  std::string out = "[";
  for (double v : values) out += fmt::format(" {:.17g},", v);
  return out + "]";
}

Eigen::Vector3d Rodrigues(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

// One value of the subset: a string, a boolean, or a (nested) array of numbers
// flattened with its shape's outer length.
struct TomlValue {
  int line = 0;
  std::string text;            // a string's content, or "true"/"false"
  std::vector<double> numbers;  // flattened
  bool is_array = false;
};

using Table = std::map<std::string, TomlValue>;

// Parses `text` into tables by name; every failure names the file and line.
std::map<std::string, Table> ParseToml(const std::string& text, const std::string& file) {
  std::map<std::string, Table> tables;
  Table* table = &tables[""];
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos && line.find('"') > hash) {
      line.resize(hash);
    }
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line[0] == '[') {
      if (line.back() != ']') ThrowBadInput("malformed table header", {file, n, ""});
      table = &tables[line.substr(1, line.size() - 2)];
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) ThrowBadInput("expected KEY = VALUE", {file, n, ""});
    std::string key = line.substr(0, eq);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    std::string value = line.substr(line.find_first_not_of(' ', eq + 1));
    TomlValue v;
    v.line = n;
    if (value.front() == '"') {
      if (value.size() < 2 || value.back() != '"') ThrowBadInput("unterminated string", {file, n, key});
      v.text = value.substr(1, value.size() - 2);
    } else if (value == "true" || value == "false") {
      v.text = value;
    } else if (value.front() == '[') {
      v.is_array = true;
      for (char& ch : value) {
        if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
      }
      std::istringstream numbers(value);
      std::string token;
      while (numbers >> token) {
        char* end = nullptr;
        const double x = std::strtod(token.c_str(), &end);
        if (*end != '\0') ThrowBadInput("not a number: " + token, {file, n, key});
        v.numbers.push_back(x);
      }
    } else {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (*end != '\0') ThrowBadInput("unsupported value: " + value, {file, n, key});
      v.numbers = {x};
    }
    (*table)[key] = v;
  }
  return tables;
}

const TomlValue& Get(const Table& table, const std::string& section, const std::string& key,
                     const std::string& file, std::size_t count) {
  const auto it = table.find(key);
  if (it == table.end()) ThrowBadInput("missing", {file, 0, section + "." + key});
  if (count > 0 && it->second.numbers.size() != count) {
    ThrowBadInput(fmt::format("expected {} numbers, got {}", count, it->second.numbers.size()),
                  {file, it->second.line, section + "." + key});
  }
  return it->second;
}

}  // namespace

void WriteAniposeToml(const fs::path& path, const Rig& rig) {
  std::string text;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    if (c.camera.model == CameraModel::kOpenCVRational) {
      ThrowUsage("camera " + c.name + ": aniposelib has no rational distortion model",
                 "calibrate with --model opencv or fisheye, or use another format");
    }
    const std::vector<double>& p = c.camera.params;
    text += fmt::format("[cam_{}]\nname = \"{}\"\nsize = [ {}, {},]\n", i, c.name,
                        c.camera.width, c.camera.height);
    text += fmt::format("matrix = [ {} {} {}]\n", Array({p[0], 0.0, p[2]}) + ",",
                        Array({0.0, p[1], p[3]}) + ",", Array({0.0, 0.0, 1.0}) + ",");
    text += "distortions = " + Array(c.camera.Distortion()) + "\n";
    const Eigen::Vector3d r = Rodrigues(c.cam_from_rig.rotation);
    const Eigen::Vector3d& t = c.cam_from_rig.translation;
    text += "rotation = " + Array({r.x(), r.y(), r.z()}) + "\n";
    text += "translation = " + Array({t.x(), t.y(), t.z()}) + "\n";
    if (c.camera.model == CameraModel::kFisheye) text += "fisheye = true\n";
    text += "\n";
  }
  text += "[metadata]\n";
  WriteFileAtomic(path, text);
}

Rig ReadAniposeToml(const fs::path& path) {
  const std::string file = path.string();
  const auto tables = ParseToml(ReadWholeFile(path), file);
  Rig rig;
  for (int i = 0;; ++i) {
    const std::string section = "cam_" + std::to_string(i);
    const auto it = tables.find(section);
    if (it == tables.end()) break;
    const Table& t = it->second;
    const bool fisheye = t.count("fisheye") && t.at("fisheye").text == "true";
    const std::vector<double>& size = Get(t, section, "size", file, 2).numbers;
    const std::vector<double>& k = Get(t, section, "matrix", file, 9).numbers;
    const TomlValue& d = Get(t, section, "distortions", file, 0);
    std::vector<double> coeffs = d.numbers;
    if (fisheye ? coeffs.size() != 4 : coeffs.size() != 5 && coeffs.size() != 4) {
      ThrowBadInput(fmt::format("{} takes {} coefficients, got {}",
                                fisheye ? "a fisheye camera" : "a camera",
                                fisheye ? "4" : "5", coeffs.size()),
                    {file, d.line, section + ".distortions"});
    }
    if (!fisheye) coeffs.resize(5, 0.0);
    const std::vector<double>& r = Get(t, section, "rotation", file, 3).numbers;
    const std::vector<double>& tr = Get(t, section, "translation", file, 3).numbers;
    RigCamera& c = rig.cameras.emplace_back();
    c.name = t.count("name") ? t.at("name").text : section;
    c.camera = Camera::Pinhole(fisheye ? CameraModel::kFisheye : CameraModel::kOpenCV,
                               static_cast<int>(size[0]), static_cast<int>(size[1]), k[0],
                               k[4], k[2], k[5]);
    c.camera.SetDistortion(coeffs);
    try {
      c.camera.Check();
    } catch (const Error& e) {
      ThrowBadInput(e.message(), {file, 0, section + ".matrix"});
    }
    const Eigen::Vector3d rvec(r[0], r[1], r[2]);
    const double angle = rvec.norm();
    const Eigen::Quaterniond q =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rvec / angle))
                  : Eigen::Quaterniond::Identity();
    c.cam_from_rig = Rigid3d(q, Eigen::Vector3d(tr[0], tr[1], tr[2]));
  }
  if (rig.cameras.empty()) ThrowBadInput("no [cam_0] table", {file, 0, "cam_0"});
  return rig;
}

}  // namespace hoikit
