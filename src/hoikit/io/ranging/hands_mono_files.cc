#include "hoikit/io/ranging/hands_mono_files.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"

namespace hoikit {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

json TruthToJson(const HandsMonoFrame& f) {
  const HandsMonoTruth& t = f.truth;
  json j;
  j["frame"] = f.keypoints.frame;
  j["sequence"] = t.sequence;
  j["subject"] = t.subject;
  j["distance_cm"] = t.condition.distance_cm;
  j["environment"] =
      t.condition.environment == Environment::kIndoor ? "indoor" : "outdoor";
  j["occluded"] = t.condition.occluded;
  j["pose"] = t.pose;
  j["complex"] = t.complex;
  j["distance_m"] = t.distance;
  j["palm_in_cam_m"] = Vec(t.palm_in_cam);
  j["keypoints_in_cam_m"] = json::array();
  for (const auto& p : t.keypoints_in_cam) j["keypoints_in_cam_m"].push_back(Vec(p));
  j["noise_px"] = t.noise_px;
  j["occluded_keypoints"] = t.occluded;
  j["keypoint_noise_px"] = t.keypoint_noise_px;
  j["world_noise_m"] = t.world_noise_m;
  j["palm_tilt_rad"] = t.palm_tilt;
  return j;
}

void WriteLines(const std::filesystem::path& keypoints,
                const std::filesystem::path& truth,
                const std::vector<HandsMonoFrame>& frames) {
  std::string k, g;
  for (const auto& f : frames) {
    k += KeypointFrameToJson(f.keypoints) + "\n";
    g += TruthToJson(f).dump() + "\n";
  }
  WriteFileAtomic(keypoints, k);
  WriteFileAtomic(truth, g);
}

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::istringstream in(
      ReadWholeFile(path, "cannot read", "is this a hands-mono session folder?"));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

json ReadJson(const std::filesystem::path& path) {
  const json j = json::parse(
      ReadWholeFile(path, "cannot read", "run hoikit simulate hands-mono --out DIR"),
      nullptr, false);
  if (j.is_discarded() || !j.is_object())
    ThrowBadInput("not a JSON object", {path.string()});
  return j;
}

std::vector<LabelledFrame> ReadLabelled(const std::filesystem::path& dir,
                                        const json& entry) {
  const auto kp = dir / entry.at("keypoints").get<std::string>();
  const auto gt = dir / entry.at("truth").get<std::string>();
  const std::vector<std::string> k = ReadLines(kp), g = ReadLines(gt);
  if (k.size() != g.size()) {
    ThrowBadInput("has " + std::to_string(g.size()) + " lines but " + kp.string() +
                      " has " + std::to_string(k.size()),
                  {gt.string()});
  }
  std::vector<LabelledFrame> out;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const KeypointFrame frame = ParseKeypointLine(k[i], kp.string(), line);
    if (frame.hands.empty()) continue;
    const json t = json::parse(g[i], nullptr, false);
    if (t.is_discarded()) ThrowBadInput("not JSON", {gt.string(), line});
    try {
      LabelledFrame l;
      l.detection = frame.hands[0];
      l.distance = t.at("distance_m").get<double>();
      l.t = frame.t;
      l.subject = t.at("subject").get<int>();
      l.condition.distance_cm = t.at("distance_cm").get<int>();
      l.condition.environment = t.at("environment").get<std::string>() == "outdoor"
                                    ? Environment::kOutdoor
                                    : Environment::kIndoor;
      l.condition.occluded = t.at("occluded").get<bool>();
      const auto c = t.at("palm_in_cam_m").get<std::vector<double>>();
      if (c.size() != 3) {
        ThrowBadInput("must be [x, y, z]", {gt.string(), line, "palm_in_cam_m"});
      }
      l.palm_in_cam = {c[0], c[1], c[2]};
      const double noise_px = t.at("noise_px").get<double>();
      const auto occluded = t.at("occluded_keypoints").get<std::vector<int>>();
      // Sessions written before the per-keypoint noise was recorded: the visible palm
      // keypoints at noise_px, the hidden ones without information, no world prior.
      std::vector<double> kp_noise(kNumHandKeypoints, 0.0), world_noise;
      if (t.contains("keypoint_noise_px")) {
        kp_noise = t.at("keypoint_noise_px").get<std::vector<double>>();
        world_noise = t.at("world_noise_m").get<std::vector<double>>();
      } else {
        for (int idx : kPalmKeypoints) {
          if (std::find(occluded.begin(), occluded.end(), idx) == occluded.end())
            kp_noise[idx] = noise_px;
        }
      }
      world_noise.resize(kNumHandKeypoints, 0.0);
      if (kp_noise.size() != kNumHandKeypoints) {
        ThrowBadInput("must have 21 values", {gt.string(), line, "keypoint_noise_px"});
      }
      const auto& pts = t.at("keypoints_in_cam_m");
      for (int j = 0; j < 5; ++j) {
        const int idx = kPalmKeypoints[j];
        const auto p = pts.at(idx).get<std::vector<double>>();
        if (p.size() != 3) {
          ThrowBadInput("must be [x, y, z]", {gt.string(), line, "keypoints_in_cam_m"});
        }
        l.bound.palm_in_cam[j] = {p[0], p[1], p[2]};
        l.bound.noise_px[j] = kp_noise[idx];
        l.bound.world_noise_m[j] = world_noise[idx];
      }
      out.push_back(std::move(l));
    } catch (const json::exception& e) {
      ThrowBadInput(std::string("malformed truth: ") + e.what(), {gt.string(), line});
    }
  }
  return out;
}

}  // namespace

void WriteHandsMonoFiles(const std::filesystem::path& dir,
                         const HandsMonoSession& session) {
  WriteIntrinsicsYaml(dir / "camera.yaml", session.camera);
  json j;
  j["format"] = "hoikit-hands-mono";
  j["version"] = 1;
  j["seed"] = session.seed;
  j["camera"] = "camera.yaml";
  j["device_orientation"] = {{"convention", "intrinsic_zyx (world_from_cam)"},
                             {"yaw_rad", session.device.yaw},
                             {"pitch_rad", session.device.pitch},
                             {"roll_rad", session.device.roll}};
  j["camera_height_m"] = session.camera_height;
  j["calibration_distance_m"] = session.calibration_distance;
  j["distances_cm"] = session.distances_cm;
  j["frames_per_sequence"] = session.frames_per_sequence;
  j["subjects"] = json::array();
  for (const auto& s : session.subjects) {
    const std::string name = "calibration_s" + std::to_string(s.id) + ".jsonl";
    WriteLines(dir / "keypoints" / name, dir / "ground_truth" / name, s.calibration);
    j["subjects"].push_back(
        {{"id", s.id},
         {"side", std::string(HandSideName(s.side))},
         {"size", s.size},
         {"calibration",
          {{"keypoints", "keypoints/" + name}, {"truth", "ground_truth/" + name}}}});
  }
  WriteLines(dir / "keypoints/fit.jsonl", dir / "ground_truth/fit.jsonl", session.fit);
  WriteLines(dir / "keypoints/test.jsonl", dir / "ground_truth/test.jsonl", session.test);
  j["fit"] = {{"keypoints", "keypoints/fit.jsonl"}, {"truth", "ground_truth/fit.jsonl"}};
  j["test"] = {{"keypoints", "keypoints/test.jsonl"},
               {"truth", "ground_truth/test.jsonl"}};
  WriteFileAtomic(dir / "session.json", j.dump(2) + "\n");
}

RangingDataset ReadHandsMonoDataset(const std::filesystem::path& dir) {
  const std::filesystem::path meta_path = dir / "session.json";
  const json meta = ReadJson(meta_path);
  RangingDataset data;
  try {
    if (meta.at("format") != "hoikit-hands-mono") {
      ThrowBadInput("not a hands-mono session", {meta_path.string(), 0, "format"});
    }
    data.camera = ReadIntrinsicsYaml(dir / meta.at("camera").get<std::string>()).camera;
    const json& d = meta.at("device_orientation");
    data.device = {d.at("yaw_rad").get<double>(), d.at("pitch_rad").get<double>(),
                   d.at("roll_rad").get<double>()};
    data.calibration_distance = meta.at("calibration_distance_m").get<double>();
    data.fit = ReadLabelled(dir, meta.at("fit"));
    data.test = ReadLabelled(dir, meta.at("test"));
    for (const json& s : meta.at("subjects")) {
      std::vector<HandDetection> seq;
      std::vector<PalmBoundFrame> bound;
      for (const LabelledFrame& f : ReadLabelled(dir, s.at("calibration"))) {
        seq.push_back(f.detection);
        bound.push_back(f.bound);
        data.calibration_environment = f.condition.environment;
      }
      data.calibration.push_back(std::move(seq));
      data.calibration_bound.push_back(std::move(bound));
    }
  } catch (const json::exception& e) {
    ThrowBadInput(std::string("malformed: ") + e.what(), {meta_path.string()});
  }
  return data;
}

}  // namespace hoikit
