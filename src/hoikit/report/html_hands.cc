// The multi-view hands section (html_sections.h): the triangulated keypoints' MPJPE
// per keypoint against the truth, how often each camera's detections were kept by
// RANSAC (seed 003 C.2's valid_c), and the hand fit's MPJPE / MPVPE.
#include <string>

#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_text.h"

namespace hoikit {
namespace {

std::string KeypointErrors(const HandsReportData& h) {
  const HandKeypointErrors e = ComputeHandKeypointErrors(*h.keypoints3d, *h.truth);
  if (e.total_points == 0) {
    return HtmlAbsentNote("no triangulated keypoint lies in the truth's frames");
  }
  HtmlTable t{"hands-mpjpe",
              "MPJPE per keypoint against the truth (mm)",
              {"keypoint", "name", "points", "MPJPE (mm)"},
              {}};
  std::vector<BarItem> bars;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    t.rows.push_back({std::to_string(k), HtmlEscape(HandKeypointName(k)),
                      std::to_string(e.points[k]), HtmlNumber(e.mpjpe_mm[k])});
    bars.push_back({std::to_string(k), e.mpjpe_mm[k]});
  }
  t.rows.push_back(
      {"all", "", std::to_string(e.total_points), HtmlNumber(e.mpjpe_mm_all)});
  return "<div class=\"charts\">" +
         SvgBarChart("hands-mpjpe", "MPJPE per keypoint (0 wrist; 4, 8, 12, 16, 20 tips)",
                     bars, "mm") +
         "</div>\n" + t.Render() +
         "<p class=\"note\">Every triangulated point of a row in the truth's frames; "
         "`hoikit hands triangulate` prints its MPJPE over the points its per-frame "
         "oracle (at least two good views) triangulated too, so it can be lower.</p>\n";
}

std::string CameraValidity(const HandsReportData& h) {
  const std::vector<std::string> cameras =
      h.rig ? h.rig->rig.Names() : std::vector<std::string>{};
  const MultiviewTruth* truth = h.truth ? &*h.truth.value : nullptr;
  HtmlTable t{
      "hands-validity",
      "Per camera: hand views kept by RANSAC (at least one keypoint valid) and "
      "keypoints kept" +
          std::string(truth ? "; the truth's gross-error rate of its detections" : ""),
      {"camera", "hand views", "views kept (%)", "keypoints kept (%)"},
      {}};
  if (truth) t.header.push_back("gross errors, truth (%)");
  std::vector<BarItem> bars;
  for (const HandCameraValidity& v :
       ComputeHandCameraValidity(*h.keypoints3d, cameras, truth)) {
    std::vector<std::string> row = {HtmlEscape(v.camera), std::to_string(v.hand_views),
                                    HtmlPercent(v.KeptViewFraction(), 1),
                                    HtmlPercent(v.KeptKeypointFraction(), 1)};
    if (truth) row.push_back(HtmlPercent(v.GrossFraction(), 1));
    t.rows.push_back(std::move(row));
    bars.push_back({v.camera, 100.0 * v.KeptKeypointFraction()});
  }
  return "<div class=\"charts\">" +
         SvgBarChart("hands-validity", "Keypoints kept by RANSAC per camera", bars, "%") +
         "</div>\n" + t.Render();
}

std::string FitFigures(const HandsReportData& h) {
  if (!h.fit) return HtmlAbsentNote(h.fit.absent);
  std::size_t hands = 0;
  for (const FittedRow& row : *h.fit) hands += row.hands.size();
  std::string body = "<p>hands/hand_fit.jsonl: " + std::to_string(h.fit->size()) +
                     " rows, " + std::to_string(hands) + " fitted hands.</p>\n";
  if (!h.fit_evaluation) return body + HtmlAbsentNote(h.fit_evaluation.absent);
  const HandEvalSummary& e = *h.fit_evaluation;
  HtmlTable t{"hands-fit",
              "The hand fit against the truth (mm; PA: after Procrustes "
              "alignment with scale)",
              {"hand-frames", "MPJPE", "PA-MPJPE", "MPVPE", "PA-MPVPE"},
              {}};
  const bool vertices = e.vertices.has_value();
  t.rows.push_back({std::to_string(e.num_evaluated),
                    HtmlNumber(1000.0 * e.keypoints.mean),
                    HtmlNumber(1000.0 * e.keypoints_pa.mean),
                    vertices ? HtmlNumber(1000.0 * e.vertices->mean) : "\u2013",
                    e.vertices_pa ? HtmlNumber(1000.0 * e.vertices_pa->mean) : "\u2013"});
  body += t.Render();
  if (!vertices)
    body += HtmlAbsentNote("MPVPE: the truth has no meshes of the model's size");
  return body;
}

}  // namespace

std::string HandsSection(const SessionReportData& d) {
  const HandsReportData& h = d.hands;
  const std::string title = "Multi-view hands";
  if (!h.keypoints3d && !h.fit) {
    return HtmlAbsentSection("hands", title, h.keypoints3d.absent + "; " + h.fit.absent);
  }
  std::string body;
  if (h.keypoints3d) {
    std::size_t hands = 0;
    for (const Hands3dRow& row : *h.keypoints3d) hands += row.hands.size();
    body += "<h3>Triangulated keypoints</h3><p>hands/keypoints3d.jsonl: " +
            std::to_string(h.keypoints3d->size()) + " rows, " + std::to_string(hands) +
            " hands.</p>\n";
    body += h.truth ? KeypointErrors(h) : HtmlAbsentNote(h.truth.absent);
    body += CameraValidity(h);
  } else {
    body += HtmlAbsentNote(h.keypoints3d.absent);
  }
  body += "<h3>Hand fit</h3>\n" + FitFigures(h);
  return HtmlSection("hands", title, body);
}

}  // namespace hoikit
