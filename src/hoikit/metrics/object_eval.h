// Object pose evaluation over a test set (BOP / YCB-Video): every ground-truth
// instance gets the estimate(s) of its image and object with the highest scores (as
// many as there are instances, matched greedily by ADD-S), and its ADD, ADD-S,
// rotation and translation errors. A missing estimate, or one that is not finite,
// is a failure with infinite ADD / ADD-S (as the YCB-Video toolbox counts missed
// detections) and is left out of the rotation / translation means.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hoikit/metrics/pose_error.h"

namespace hoikit {

struct ObjectModel {
  Eigen::Matrix3Xd points;  // model points in the model frame, metres
  double diameter = 0.0;    // metres (0: computed from the points)
  bool symmetric = false;   // ADD(-S) uses ADD-S for symmetric objects
};

struct PoseRecord {
  int scene_id = 0;
  int image_id = 0;
  int object_id = 0;
  double score = 1.0;  // estimates only
  ObjectPose pose;
};

struct InstanceResult {
  int scene_id = 0, image_id = 0, object_id = 0;
  bool estimated = false;          // an estimate was matched and is finite
  double add = 0.0;                // metres (+inf when not estimated)
  double adds = 0.0;               // metres (+inf when not estimated)
  double rotation_error = 0.0;     // radians (NaN when not estimated)
  double translation_error = 0.0;  // metres (NaN when not estimated)
};

struct ObjectMetrics {
  int instances = 0;
  int missing = 0;                      // no finite estimate
  double add_auc = 0.0;                 // YCB-Video AUC of ADD, [0, 1]
  double adds_auc = 0.0;                // YCB-Video AUC of ADD-S
  double add_below_2cm = 0.0;           // fraction with ADD < 2 cm
  double adds_below_2cm = 0.0;          // fraction with ADD-S < 2 cm
  double add_or_adds_01d = 0.0;         // ADD(-S)-0.1D accuracy, [0, 1]
  double mean_rotation_error = 0.0;     // radians, estimated instances
  double mean_translation_error = 0.0;  // metres, estimated instances
};

struct ObjectEvalOptions {
  double auc_max_distance = 0.1;   // metres (YCB-Video: 10 cm)
  double below_threshold = 0.02;   // metres (YCB-Video: 2 cm)
  double diameter_fraction = 0.1;  // ADD(-S)-0.1D
  void Check() const;
};

struct ObjectEvalSummary {
  std::vector<InstanceResult> instances;
  std::vector<int> unknown_objects;         // estimates for objects without a model
  std::vector<std::string> failures;        // "scene S image I object O: reason"
  std::map<int, ObjectMetrics> per_object;  // by object id
  ObjectMetrics all;                        // over every instance
};

// `models` by object id. Throws hoikit::Error (bad input) when there is no ground
// truth, or a ground-truth object has no model.
ObjectEvalSummary EvaluateObjects(const std::vector<PoseRecord>& gt,
                                  const std::vector<PoseRecord>& estimates,
                                  const std::map<int, ObjectModel>& models,
                                  const ObjectEvalOptions& options = {});

// The metrics of a set of instance results (used per object and overall).
ObjectMetrics SummariseInstances(const std::vector<InstanceResult>& results,
                                 const std::map<int, ObjectModel>& models,
                                 const std::map<int, double>& diameters,
                                 const ObjectEvalOptions& options);

}  // namespace hoikit
