#include "hoikit/report/object_register_report.h"

#include <Eigen/Geometry>
#include <numbers>
#include <string>

#include "hoikit/core/angles.h"
#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {


// Where the object's origin sits in the body frame (metres).
Eigen::Vector3d Origin(const Rigid3d& object_from_body) {
  return object_from_body.Inverse().translation;
}

void PrintPose(const char* label, const Rigid3d& pose, FILE* out) {
  const Eigen::AngleAxisd turn(pose.rotation);
  const Eigen::Vector3d t = pose.translation * 1e3;
  std::fprintf(out, "%s: rotation %.3f deg about (%.4f, %.4f, %.4f), translation (%.3f, %.3f, %.3f) mm\n",
               label, turn.angle() * kDegreesPerRadian, turn.axis().x(), turn.axis().y(),
               turn.axis().z(), t.x(), t.y(), t.z());
}

}  // namespace

void PrintObjectRegister(const ObjectRegisterSummary& summary, FILE* out) {
  const GlobalRegistration& g = summary.registration;
  const ObjectRegistration& best = g.best;
  std::fprintf(out, "Object pose from %zu markers on a %d-face mesh (%s)\n",
               summary.marker_ids.size(), summary.mesh_faces,
               summary.from_init ? "refined from the initial pose"
                                 : (std::to_string(g.starts) + " starts, " +
                                    std::to_string(g.minima) + " distinct minima")
                                       .c_str());
  PrintPose("object_from_body", best.object_from_body, out);
  if (best.determined) {
    std::fprintf(out, "1 sigma: rotation %.3f deg, translation %.3f mm\n",
                 best.rotation_sigma * kDegreesPerRadian, best.translation_sigma * 1e3);
  } else {
    std::fprintf(out, "NOT DETERMINED: %s\n", best.undetermined_reason.c_str());
  }
  std::fprintf(out, "Eq. 2 objective %.4f mm over %d of %zu markers within alpha\n",
               best.objective * 1e3, best.used_markers, best.markers.size());
  std::fprintf(out, "%6s %12s %8s %s\n", "marker", "distance_mm", "side", "used");
  for (std::size_t k = 0; k < best.markers.size(); ++k) {
    const MarkerFit& m = best.markers[k];
    std::fprintf(out, "%6d %12.3f %8s %s\n", summary.marker_ids[k], m.signed_distance * 1e3,
                 m.signed_distance < 0.0 ? "inside" : "outside",
                 m.used ? "yes" : "no (beyond alpha)");
  }
  if (g.ambiguous()) {
    std::fprintf(out, "AMBIGUOUS: %zu other poses fit the markers as well (a symmetric "
                      "object?):\n",
                 g.alternatives.size());
    for (std::size_t i = 0; i < g.alternatives.size(); ++i) {
      const Rigid3d& pose = g.alternatives[i].object_from_body;
      std::fprintf(out, "  %zu: %.2f deg from the best, origin %.2f mm away, score %+.3g mm^2\n",
                   i + 1, RotationDistance(pose, best.object_from_body) * kDegreesPerRadian,
                   (Origin(pose) - Origin(best.object_from_body)).norm() * 1e3,
                   (g.alternative_scores[i] - g.score) * 1e6);
    }
  }
  if (!summary.output.empty()) std::fprintf(out, "wrote %s\n", summary.output.c_str());
}

nlohmann::json ObjectRegisterJson(const ObjectRegisterSummary& summary) {
  const GlobalRegistration& g = summary.registration;
  const ObjectRegistration& best = g.best;
  nlohmann::json json;
  json["object_from_body"] = RowMajorJson(best.object_from_body.ToMatrix4());
  json["determined"] = best.determined;
  json["undetermined_reason"] = best.undetermined_reason;
  json["rotation_sigma_deg"] =
      best.determined ? JsonNumberOrNull(best.rotation_sigma * kDegreesPerRadian) : nlohmann::json();
  json["translation_sigma_mm"] =
      best.determined ? JsonNumberOrNull(best.translation_sigma * 1e3) : nlohmann::json();
  json["objective_m"] = JsonNumberOrNull(best.objective);
  json["used_markers"] = best.used_markers;
  nlohmann::json markers = nlohmann::json::array();
  for (std::size_t k = 0; k < best.markers.size(); ++k) {
    const MarkerFit& m = best.markers[k];
    markers.push_back({{"id", summary.marker_ids[k]},
                       {"signed_distance_mm", JsonNumberOrNull(m.signed_distance * 1e3)},
                       {"inside", m.signed_distance < 0.0},
                       {"used", m.used}});
  }
  json["markers"] = markers;
  json["from_init"] = summary.from_init;
  json["starts"] = g.starts;
  json["minima"] = g.minima;
  json["score_m2"] = JsonNumberOrNull(g.score);
  json["ambiguous"] = g.ambiguous();
  nlohmann::json alternatives = nlohmann::json::array();
  for (std::size_t i = 0; i < g.alternatives.size(); ++i) {
    const Rigid3d& pose = g.alternatives[i].object_from_body;
    alternatives.push_back(
        {{"object_from_body", RowMajorJson(pose.ToMatrix4())},
         {"rotation_from_best_deg",
          JsonNumberOrNull(RotationDistance(pose, best.object_from_body) * kDegreesPerRadian)},
         {"origin_from_best_mm",
          JsonNumberOrNull((Origin(pose) - Origin(best.object_from_body)).norm() * 1e3)},
         {"score_m2", JsonNumberOrNull(g.alternative_scores[i])}});
  }
  json["alternatives"] = alternatives;
  json["output"] = summary.output.string();
  json["timing_s"] = {{"object_register", summary.seconds}};
  return json;
}

void PrintObjectRegisterReport(const ObjectRegisterSummary& summary, bool json, FILE* out,
                               FILE* err) {
  if (json) {
    std::fprintf(out, "%s\n", ObjectRegisterJson(summary).dump(2).c_str());
  } else {
    PrintObjectRegister(summary, out);
  }
  const GlobalRegistration& g = summary.registration;
  if (!g.best.determined) {
    std::fprintf(err, "hoikit object register: warning: the pose is not determined: %s\n",
                 g.best.undetermined_reason.c_str());
  }
  if (g.ambiguous()) {
    std::fprintf(err,
                 "hoikit object register: warning: ambiguous: %zu other poses fit the "
                 "markers as well\n",
                 g.alternatives.size());
  }
}

}  // namespace hoikit
