#include "hoikit/report/hand_model_report.h"

#include <string>

namespace hoikit {
namespace {

std::string Licence(const HandModelInfo& info) {
  return info.origin == HandMeshOrigin::kMano
             ? "MANO's licence (mano.is.tue.mpg.de): do not redistribute"
             : "hoikit's stand-in, licence-free (not MANO)";
}

}  // namespace

nlohmann::ordered_json HandModelInfoJson(const HandModelInfo& i) {
  return {{"path", i.path.string()},
          {"description", i.description},
          {"side", std::string(HandSideName(i.side))},
          {"origin", i.origin == HandMeshOrigin::kMano ? "mano" : "stand-in"},
          {"licence", Licence(i)},
          {"left_shapedirs_fixed", i.left_shapedirs_fixed},
          {"vertices", i.vertices},
          {"faces", i.faces},
          {"closed", i.closed},
          {"shape", i.shape},
          {"pca_components", i.pca_components},
          {"tip_vertices", i.tip_vertices},
          {"extent_mm", {1e3 * i.extent.x(), 1e3 * i.extent.y(), 1e3 * i.extent.z()}},
          {"wrist_to_middle_tip_mm", 1e3 * i.wrist_to_middle_tip},
          {"weights_sum_error", i.weights_sum_error},
          {"regressor_sum_error", i.regressor_sum_error},
          {"file_bytes", i.file_bytes}};
}

void PrintHandModelInfo(const HandModelInfo& i, FILE* out) {
  std::fprintf(out, "%s: %s\n", i.path.c_str(), i.description.c_str());
  std::fprintf(
      out,
      "  %s hand, %d vertices, %d faces (%s), %d shape directions, %d PCA "
      "components%s\n",
      std::string(HandSideName(i.side)).c_str(), i.vertices, i.faces,
      i.closed ? "closed" : "open: no inside", i.shape, i.pca_components,
      i.left_shapedirs_fixed ? ", left shapedirs x negated (vchoutas/smplx#48)" : "");
  std::fprintf(out, "  fingertip vertices %d %d %d %d %d (thumb..pinky)\n",
               i.tip_vertices[0], i.tip_vertices[1], i.tip_vertices[2], i.tip_vertices[3],
               i.tip_vertices[4]);
  std::fprintf(out,
               "  rest mesh %.1f x %.1f x %.1f mm, wrist to middle tip %.1f mm; weights "
               "sum to 1 within %.1e, regressor rows within %.1e\n",
               1e3 * i.extent.x(), 1e3 * i.extent.y(), 1e3 * i.extent.z(),
               1e3 * i.wrist_to_middle_tip, i.weights_sum_error, i.regressor_sum_error);
  std::fprintf(out, "  licence: %s\n", Licence(i).c_str());
}

nlohmann::ordered_json HandModelImportJson(const HandModelImportSummary& s) {
  return {{"input", s.input.string()},
          {"python", s.python.string()},
          {"script", s.script.string()},
          {"right_model", s.right_model.string()},
          {"left_shapedirs_reason", s.left_shapedirs_reason},
          {"posedirs", s.half_pose_dirs ? "half" : "float32"},
          {"posedirs_rounding_bound_m", s.posedirs_rounding_bound_m},
          {"seconds", s.seconds},
          {"model", HandModelInfoJson(s.model)}};
}

void PrintHandModelImport(const HandModelImportSummary& s, FILE* out) {
  std::fprintf(out, "%s\n", s.BriefReport().c_str());
}

}  // namespace hoikit
