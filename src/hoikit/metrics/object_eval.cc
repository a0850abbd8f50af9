#include "hoikit/metrics/object_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/metrics/ycb_auc.h"

namespace hoikit {
namespace {

constexpr double kNoMatch = std::numeric_limits<double>::infinity();  // no pair found yet
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Key = std::tuple<int, int, int>;  // scene, image, object

Key KeyOf(const PoseRecord& r) { return {r.scene_id, r.image_id, r.object_id}; }

std::string Describe(const Key& k) {
  return "scene " + std::to_string(std::get<0>(k)) + " image " +
         std::to_string(std::get<1>(k)) + " object " + std::to_string(std::get<2>(k));
}

InstanceResult Missing(const Key& k) {
  InstanceResult r;
  std::tie(r.scene_id, r.image_id, r.object_id) = k;
  r.add = r.adds = kNoMatch;
  r.rotation_error = r.translation_error = kNaN;
  return r;
}

InstanceResult Score(const Key& k, const ObjectPose& est, const ObjectPose& gt,
                     const ObjectModelPoints& model) {
  InstanceResult r;
  std::tie(r.scene_id, r.image_id, r.object_id) = k;
  r.estimated = true;
  r.add = AddError(est, gt, model.points());
  r.adds = AddSError(est, gt, model);
  r.rotation_error = RotationErrorRad(est.rotation, gt.rotation);
  r.translation_error = TranslationError(est.translation, gt.translation);
  return r;
}

}  // namespace

void ObjectEvalOptions::Check() const {
  HOIKIT_CHECK_OPTION(ObjectEvalOptions, auc_max_distance, auc_max_distance > 0.0);
  HOIKIT_CHECK_OPTION(ObjectEvalOptions, below_threshold, below_threshold > 0.0);
  HOIKIT_CHECK_OPTION(ObjectEvalOptions, diameter_fraction, diameter_fraction > 0.0);
}

ObjectMetrics SummariseInstances(const std::vector<InstanceResult>& results,
                                 const std::map<int, ObjectModel>& models,
                                 const std::map<int, double>& diameters,
                                 const ObjectEvalOptions& options) {
  ObjectMetrics m;
  m.instances = static_cast<int>(results.size());
  if (results.empty()) return m;
  std::vector<double> add, adds;
  double re_sum = 0.0, te_sum = 0.0;
  int correct = 0, estimated = 0;
  for (const InstanceResult& r : results) {
    add.push_back(r.add);
    adds.push_back(r.adds);
    if (!r.estimated) {
      ++m.missing;
      continue;
    }
    ++estimated;
    re_sum += r.rotation_error;
    te_sum += r.translation_error;
    const bool symmetric = models.at(r.object_id).symmetric;
    if (AddCorrect(symmetric ? r.adds : r.add, diameters.at(r.object_id),
                   options.diameter_fraction)) {
      ++correct;
    }
  }
  m.add_auc = YcbVideoAuc(add, options.auc_max_distance);
  m.adds_auc = YcbVideoAuc(adds, options.auc_max_distance);
  m.add_below_2cm = FractionBelow(add, options.below_threshold);
  m.adds_below_2cm = FractionBelow(adds, options.below_threshold);
  m.add_or_adds_01d = static_cast<double>(correct) / m.instances;
  if (estimated > 0) {
    m.mean_rotation_error = re_sum / estimated;
    m.mean_translation_error = te_sum / estimated;
  }
  return m;
}

ObjectEvalSummary EvaluateObjects(const std::vector<PoseRecord>& gt,
                                  const std::vector<PoseRecord>& estimates,
                                  const std::map<int, ObjectModel>& models,
                                  const ObjectEvalOptions& options) {
  options.Check();
  if (gt.empty()) ThrowBadInput("the ground truth has no object instances");
  std::map<int, std::unique_ptr<ObjectModelPoints>> indexed;
  std::map<int, double> diameters;
  for (const PoseRecord& r : gt) {
    if (indexed.count(r.object_id)) continue;
    const auto it = models.find(r.object_id);
    if (it == models.end()) {
      ThrowBadInput("no model for object " + std::to_string(r.object_id) +
                    " of the ground truth");
    }
    indexed[r.object_id] = std::make_unique<ObjectModelPoints>(it->second.points);
    diameters[r.object_id] = it->second.diameter > 0.0 ? it->second.diameter
                                                       : ModelDiameter(it->second.points);
  }

  std::map<Key, std::vector<const PoseRecord*>> gt_groups, est_groups;
  for (const PoseRecord& r : gt) gt_groups[KeyOf(r)].push_back(&r);
  ObjectEvalSummary s;
  for (const PoseRecord& r : estimates) {
    if (!models.count(r.object_id)) {
      if (std::find(s.unknown_objects.begin(), s.unknown_objects.end(), r.object_id) ==
          s.unknown_objects.end()) {
        s.unknown_objects.push_back(r.object_id);
      }
      continue;
    }
    est_groups[KeyOf(r)].push_back(&r);
  }

  std::vector<std::pair<Key, std::vector<const PoseRecord*>>> groups(gt_groups.begin(),
                                                                     gt_groups.end());
  std::vector<std::vector<InstanceResult>> results(groups.size());
  std::vector<std::vector<std::string>> failures(groups.size());
  ParallelFor(0, groups.size(), [&](std::size_t g) {
    const Key& key = groups[g].first;
    const std::vector<const PoseRecord*>& truths = groups[g].second;
    const ObjectModelPoints& model = *indexed.at(std::get<2>(key));
    std::vector<const PoseRecord*> candidates;
    if (const auto it = est_groups.find(key); it != est_groups.end()) {
      candidates = it->second;
    }
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const PoseRecord* a, const PoseRecord* b) { return a->score > b->score; });
    if (candidates.size() > truths.size()) candidates.resize(truths.size());
    std::vector<bool> taken(truths.size(), false);
    for (const PoseRecord* est : candidates) {
      if (!est->pose.AllFinite()) {
        failures[g].push_back(Describe(key) + ": the estimate is not finite");
        continue;
      }
      // Greedy: the unmatched instance with the smallest ADD-S.
      std::size_t best = truths.size();
      if (truths.size() == 1) best = 0;
      double best_adds = kNoMatch;
      for (std::size_t t = 0; t < truths.size() && truths.size() > 1; ++t) {
        if (taken[t]) continue;
        const double e = AddSError(est->pose, truths[t]->pose, model);
        if (best == truths.size() || e < best_adds) {
          best = t;
          best_adds = e;
        }
      }
      taken[best] = true;
      results[g].push_back(Score(key, est->pose, truths[best]->pose, model));
    }
    for (std::size_t t = 0; t < truths.size(); ++t) {
      if (taken[t]) continue;
      results[g].push_back(Missing(key));
      if (candidates.empty()) failures[g].push_back(Describe(key) + ": no estimate");
    }
  });

  std::map<int, std::vector<InstanceResult>> by_object;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const InstanceResult& r : results[g]) {
      s.instances.push_back(r);
      by_object[r.object_id].push_back(r);
    }
    s.failures.insert(s.failures.end(), failures[g].begin(), failures[g].end());
  }
  for (const auto& [id, rs] : by_object) {
    s.per_object[id] = SummariseInstances(rs, models, diameters, options);
  }
  s.all = SummariseInstances(s.instances, models, diameters, options);
  return s;
}

}  // namespace hoikit
