#include "hoikit/tracking/track_stats.h"

#include <cmath>
#include <map>

namespace hoikit {

BodyErrorTable MakeBodyErrorTable(const std::string& body,
                                  const std::vector<std::string>& cameras,
                                  const std::vector<SolvedBody>& solves) {
  BodyErrorTable table;
  table.body = body;
  std::map<std::string, std::vector<double>> errors;
  std::map<std::string, int> markers;
  std::vector<double> all_errors;
  std::vector<Eigen::Vector2d> directions;
  int all_markers = 0;
  for (const SolvedBody& solve : solves) {
    if (solve.result == nullptr || !solve.result->ok || solve.views == nullptr) continue;
    const std::vector<BodyView>& views = *solve.views;
    for (const CornerResidual& r : solve.result->residuals) {
      const std::string& camera = views[r.view].camera;
      const double e = std::hypot(r.dx, r.dy);
      errors[camera].push_back(e);
      all_errors.push_back(e);
      directions.emplace_back(r.dx, r.dy);
      if (r.corner == 0) {
        ++markers[camera];
        ++all_markers;
      }
    }
  }
  for (const std::string& camera : cameras) {
    ErrorTableRow& row = table.rows.emplace_back();
    row.camera = camera;
    row.stats = ComputeErrorStats(errors[camera]);
    row.num_markers = markers[camera];
  }
  ErrorTableRow& overall = table.rows.emplace_back();
  overall.camera = "overall";
  overall.stats = ComputeErrorStats(std::move(all_errors));
  overall.num_markers = all_markers;
  table.direction = ComputeErrorDirection(directions);
  return table;
}

std::vector<BodyErrorTable> MakeTrackTables(const TrackResult& result,
                                            const std::vector<std::string>& cameras,
                                            const std::vector<std::string>& fingers) {
  std::vector<BodyErrorTable> tables;
  std::vector<SolvedBody> object;
  for (const StepTrack& s : result.steps) object.push_back({&s.object_views, &s.object});
  tables.push_back(MakeBodyErrorTable("object", cameras, object));
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    std::vector<SolvedBody> finger;
    for (const StepTrack& s : result.steps) {
      if (f < s.fingers.size()) finger.push_back({&s.finger_views[f], &s.fingers[f]});
    }
    tables.push_back(MakeBodyErrorTable(fingers[f], cameras, finger));
  }
  return tables;
}

}  // namespace hoikit
