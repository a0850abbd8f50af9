#include "hoikit/io/tracking/pose_yaml.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/tracking/pose_check.h"
#include "hoikit/io/session/session.h"

namespace hoikit {
namespace {

[[noreturn]] void ThrowInternal(const std::string& what,
                                const std::filesystem::path& path,
                                const std::string& field) {
  throw Error(ErrorKind::kInternal, what, {path.string(), 0, field});
}

// The split "A_from_B" -> (A, B); empty strings when not of that form.
std::pair<std::string, std::string> SplitTransform(const std::string& transform) {
  const std::size_t at = transform.find("_from_");
  if (at == std::string::npos || at == 0 || at + 6 >= transform.size()) return {};
  return {transform.substr(0, at), transform.substr(at + 6)};
}

void WriteQualityEntry(YamlWriter& w, const std::string& key, const PoseQuality& q) {
  cv::FileStorage& fs = w.fs();
  fs << key << "{";
  fs << "num_cameras" << q.num_cameras;
  fs << "num_markers" << q.num_markers;
  w.Double("reproj_rms_px", q.reproj_rms_px);
  if (q.rot_sigma_deg >= 0.0 && q.trans_sigma_mm >= 0.0) {
    w.Double("rot_sigma_deg", q.rot_sigma_deg);
    w.Double("trans_sigma_mm", q.trans_sigma_mm);
  }
  fs << "}";
}

void WriteQuality(YamlWriter& w, const PoseSequence& seq) {
  if (seq.quality.empty()) return;
  cv::FileStorage& fs = w.fs();
  fs << "quality"
     << "{";
  int open_step = -1;
  for (const auto& [key, q] : seq.quality) {
    if (key.second.empty()) {
      WriteQualityEntry(w, StepName(key.first), q);
      continue;
    }
    if (key.first != open_step) {
      if (open_step >= 0) fs << "}";
      fs << StepName(key.first) << "{";
      open_step = key.first;
    }
    WriteQualityEntry(w, key.second, q);
  }
  if (open_step >= 0) fs << "}";
  fs << "}";
}

PoseQuality ReadQualityEntry(const YamlNode& n) {
  PoseQuality q;
  q.num_cameras = n.Int("num_cameras");
  q.num_markers = n.Int("num_markers");
  q.reproj_rms_px = n.Double("reproj_rms_px");
  if (n.Has("rot_sigma_deg")) q.rot_sigma_deg = n.Double("rot_sigma_deg");
  if (n.Has("trans_sigma_mm")) q.trans_sigma_mm = n.Double("trans_sigma_mm");
  if (q.num_cameras < 0 || q.num_markers < 0) n.Fail("", "counts must not be negative");
  return q;
}

}  // namespace

const Rigid3d* PoseSequence::Find(int step, const std::string& part) const {
  const auto it = poses.find({step, part});
  return it == poses.end() ? nullptr : &it->second;
}

const PoseQuality* PoseSequence::FindQuality(int step, const std::string& part) const {
  const auto it = quality.find({step, part});
  return it == quality.end() ? nullptr : &it->second;
}

std::string StepKey(int step) { return StepName(step); }

void WritePosesYaml(const std::filesystem::path& path, const PoseSequence& seq) {
  if (!IsPlainName(seq.transform) || SplitTransform(seq.transform).first.empty()) {
    ThrowInternal(
        "transform '" + seq.transform + "' is not of the form target_from_source", path,
        "transform");
  }
  if (seq.num_steps < 0) ThrowInternal("negative num_steps", path, "num_steps");
  std::set<std::string> parts;
  for (const std::string& p : seq.parts) {
    if (!IsPlainName(p))
      ThrowInternal("part '" + p + "' is not a plain name", path, "parts");
    if (!parts.insert(p).second)
      ThrowInternal("part '" + p + "' appears twice", path, "parts");
  }
  for (const auto& [key, pose] : seq.poses) {
    const auto& [step, part] = key;
    const std::string field = StepKey(step) + (part.empty() ? "" : "." + part);
    if (step < 0 || step >= seq.num_steps) {
      ThrowInternal("step outside 0.." + std::to_string(seq.num_steps - 1), path, field);
    }
    if (seq.parts.empty() != part.empty() || (!part.empty() && !parts.count(part))) {
      ThrowInternal(seq.parts.empty() ? "a part pose in a single-body sequence"
                                      : "a pose without a listed part",
                    path, field);
    }
  }

  for (const auto& [key, q] : seq.quality) {
    const std::string field =
        "quality." + StepKey(key.first) + (key.second.empty() ? "" : "." + key.second);
    if (!seq.poses.count(key)) ThrowInternal("quality without a pose", path, field);
    if (q.num_cameras < 0 || q.num_markers < 0 || !std::isfinite(q.reproj_rms_px)) {
      ThrowInternal("negative count or non-finite error", path, field);
    }
  }

  const auto [target, source] = SplitTransform(seq.transform);
  YamlWriter w(path);
  cv::FileStorage& fs = w.fs();
  w.Comment(" hoikit poses: one 4x4 " + seq.transform + " = [R t; 0 0 0 1] per step" +
            std::string(seq.parts.empty() ? "" : " and part"));
  w.Comment(" x_in_" + target + " = R x_in_" + source +
            " + t; metres; row-major. A step without a pose is absent.");
  fs << "transform" << seq.transform;
  fs << "units"
     << "metres";
  fs << "num_steps" << seq.num_steps;
  if (!seq.parts.empty()) {
    fs << "parts"
       << "[:";
    for (const std::string& p : seq.parts) fs << p;
    fs << "]";
  }
  int open_step = -1;
  for (const auto& [key, pose] : seq.poses) {
    const auto& [step, part] = key;
    if (part.empty()) {
      WriteRigidMatrix(w, StepKey(step), pose);
      continue;
    }
    if (step != open_step) {
      if (open_step >= 0) fs << "}";
      fs << StepKey(step) << "{";
      open_step = step;
    }
    WriteRigidMatrix(w, part, pose);
  }
  if (open_step >= 0) fs << "}";
  WriteQuality(w, seq);
  w.Commit();
}

PoseSequence ReadPosesYaml(const std::filesystem::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  PoseSequence seq;
  seq.transform = root.String("transform");
  if (SplitTransform(seq.transform).first.empty()) {
    root.Fail("transform", "expected target_from_source, found '" + seq.transform + "'");
  }
  if (root.Has("units") && root.String("units") != "metres") {
    root.Fail("units", "translations must be in metres");
  }
  seq.num_steps = root.Int("num_steps");
  if (seq.num_steps < 0) root.Fail("num_steps", "must not be negative");
  if (root.Has("parts")) {
    seq.parts = root.Strings("parts");
    std::set<std::string> unique;
    for (const std::string& p : seq.parts) {
      if (!IsPlainName(p) || !unique.insert(p).second) {
        root.Fail("parts", "part '" + p + "' is repeated or not a plain name");
      }
    }
  }
  for (const std::string& key : root.Keys()) {
    if (key.rfind("step_", 0) != 0) continue;
    const std::string digits = key.substr(5);
    const bool numeric = !digits.empty() && digits.size() <= 9 &&
                         std::all_of(digits.begin(), digits.end(),
                                     [](char c) { return c >= '0' && c <= '9'; });
    const int step = numeric ? std::stoi(digits) : -1;
    if (!numeric || StepKey(step) != key) {
      root.Fail(key, "expected step_NNN (three digits at least, no extra leading zeros)");
    }
    if (step >= seq.num_steps) {
      root.Fail(key, "step beyond num_steps = " + std::to_string(seq.num_steps));
    }
    if (seq.parts.empty()) {
      seq.Set(step, ReadRigidMatrix(root, key));
      continue;
    }
    const YamlNode at_step = root.Child(key);
    for (const std::string& part : at_step.Keys()) {
      if (std::find(seq.parts.begin(), seq.parts.end(), part) == seq.parts.end()) {
        at_step.Fail(part, "part is not listed in parts");
      }
      seq.Set(step, part, ReadRigidMatrix(at_step, part));
    }
  }
  if (root.Has("quality")) {
    const YamlNode quality = root.Child("quality");
    for (const std::string& step_key : quality.Keys()) {
      const YamlNode at_step = quality.Child(step_key);
      const auto add = [&](const std::string& part, const YamlNode& node) {
        const auto it =
            std::find_if(seq.poses.begin(), seq.poses.end(), [&](const auto& e) {
              return StepKey(e.first.first) == step_key && e.first.second == part;
            });
        if (it == seq.poses.end())
          node.Fail("", "quality for a pose the file does not hold");
        seq.quality[it->first] = ReadQualityEntry(node);
      };
      if (seq.parts.empty()) {
        add("", at_step);
      } else {
        for (const std::string& part : at_step.Keys()) add(part, at_step.Child(part));
      }
    }
  }
  return seq;
}

}  // namespace hoikit
