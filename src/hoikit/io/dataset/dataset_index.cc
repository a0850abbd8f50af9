#include "hoikit/io/dataset/dataset_index.h"

#include <set>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

template <int N>
nlohmann::json Rows(const Eigen::Matrix<double, N, N>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < N; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < N; ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json PathOrNull(const std::string& path) {
  return path.empty() ? nlohmann::json() : nlohmann::json(path);
}

std::string StepId(const std::string& session, int step) {
  std::string digits = std::to_string(step);
  if (digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return session + "/step_" + digits;
}

}  // namespace

std::string DatasetSample::Id() const { return StepId(session, step); }

nlohmann::json DatasetSampleJson(const DatasetSample& s) {
  nlohmann::json j;
  j["id"] = s.Id();
  j["session"] = s.session;
  j["step"] = s.step;
  j["rotation_rad"] = s.rotation_rad;
  j["images"] = nlohmann::json::object();
  for (const auto& [camera, path] : s.images) j["images"][camera] = path;
  j["rig"] = PathOrNull(s.rig);
  j["intrinsics"] = nlohmann::json::object();
  for (const auto& [camera, path] : s.intrinsics) j["intrinsics"][camera] = path;
  j["poses"] = s.poses;
  j["box_from_object"] = Rows<4>(s.box_from_object);
  j["object_from_finger"] = nlohmann::json::object();
  for (const auto& [finger, pose] : s.object_from_finger) {
    j["object_from_finger"][finger] = Rows<4>(pose);
  }
  j["contacts"] = nlohmann::json::object();
  for (const auto& [finger, c] : s.contacts) {
    j["contacts"][finger] = {{"point_in_object", Vector(c.point_in_object)},
                             {"normal_in_object", Vector(c.normal_in_object)}};
  }
  j["forces"] = nlohmann::json::object();
  for (const auto& [finger, f] : s.forces) {
    j["forces"][finger] = {{"reading_n", f.reading_n},
                           {"raw", f.raw ? nlohmann::json(*f.raw) : nlohmann::json()}};
  }
  j["labels"] = {{"source", s.labels_source},
                 {"mass_kg", s.in_object.mass_kg},
                 {"com_in_object", Vector(s.in_object.com_in_object)},
                 {"inertia_about_com_in_object", Rows<3>(s.in_object.inertia_about_com)},
                 {"com_in_box", Vector(s.in_box.com_in_object)},
                 {"inertia_about_com_in_box", Rows<3>(s.in_box.inertia_about_com)}};
  return j;
}

void WriteDatasetIndex(const std::filesystem::path& path,
                       const std::vector<nlohmann::json>& lines) {
  std::string text;
  for (const nlohmann::json& line : lines) text += line.dump() + "\n";
  WriteFileAtomic(path, text);
}

std::vector<DatasetIndexLine> ReadDatasetIndex(const std::filesystem::path& path) {
  std::istringstream in(ReadWholeFile(path, "cannot read the dataset index"));
  std::vector<DatasetIndexLine> out;
  std::set<std::pair<std::string, int>> seen;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (text.empty()) continue;
    const ErrorLocation where{path.string(), number};
    DatasetIndexLine line;
    line.value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!line.value.is_object()) ThrowBadInput("not a JSON object", where);
    const auto session = line.value.find("session");
    const auto step = line.value.find("step");
    if (session == line.value.end() || !session->is_string()) {
      ThrowBadInput("no \"session\" string", {path.string(), number, "session"});
    }
    if (step == line.value.end() || !step->is_number_integer()) {
      ThrowBadInput("no integer \"step\"", {path.string(), number, "step"});
    }
    line.session = session->get<std::string>();
    line.step = step->get<int>();
    if (!seen.insert({line.session, line.step}).second) {
      ThrowBadInput("sample " + StepId(line.session, line.step) + " appears twice",
                    where);
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace hoikit
