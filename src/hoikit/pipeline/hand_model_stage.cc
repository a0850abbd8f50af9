#include "hoikit/pipeline/hand_model_stage.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <utility>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/core/subprocess.h"
#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/io/hands/hand_mesh_file.h"
#include "hoikit/pipeline/hand_model_python.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

// Exit codes of tools/mano/import_mano.py.
constexpr int kScriptBadInput = 3, kScriptIo = 4, kScriptNoNumpy = 10;

std::int64_t FileBytes(const std::filesystem::path& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error ? 0 : static_cast<std::int64_t>(size);
}

// The script's error: the last line it wrote on stderr (it writes one).
std::string LastLine(const std::string& text) {
  std::string trimmed = text;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) {
    trimmed.pop_back();
  }
  const auto newline = trimmed.rfind('\n');
  return newline == std::string::npos ? trimmed : trimmed.substr(newline + 1);
}

bool IsFiveIds(const std::string& text) {
  int count = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    int value = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + begin, text.data() + end, value);
    if (ec != std::errc() || ptr != text.data() + end || value < 0) return false;
    ++count;
    begin = end + 1;
  }
  return count == kMeshTips;
}

// MANO_RIGHT.pkl beside MANO_LEFT.pkl (RIGHT for LEFT in the name, in the same case),
// or empty when there is none.
std::filesystem::path RightSibling(const std::filesystem::path& left) {
  std::string name = left.filename().string();
  for (const auto& [from, to] : {std::pair{"LEFT", "RIGHT"}, std::pair{"left", "right"},
                                 std::pair{"Left", "Right"}}) {
    const std::size_t at = name.find(from);
    if (at == std::string::npos) continue;
    name.replace(at, std::strlen(from), to);
    const std::filesystem::path right = left.parent_path() / name;
    return std::filesystem::is_regular_file(right) ? right : std::filesystem::path();
  }
  return {};
}

}  // namespace

HandModelInfo DescribeHandModel(const HandMeshArrays& a,
                                const std::filesystem::path& path) {
  HandModelInfo info;
  info.path = path;
  info.description = a.description;
  info.side = a.side;
  info.origin = a.origin;
  info.left_shapedirs_fixed = a.left_shapedirs_fixed;
  info.vertices = a.num_vertices();
  info.faces = a.num_faces();
  info.shape = a.num_shape();
  info.pca_components = a.num_pca_components();
  info.tip_vertices = a.tip_vertices;
  info.closed = IsClosed(TriangleMesh{a.template_vertices, a.faces});
  info.extent =
      a.template_vertices.rowwise().maxCoeff() - a.template_vertices.rowwise().minCoeff();
  const HandMeshModel model(a);
  HandPoseSpace flat;
  flat.flat_hand_mean = true;
  const PosedHandMesh rest = PoseHandMesh(model, flat, {});
  info.wrist_to_middle_tip = (rest.keypoints[kMiddleTip] - rest.keypoints[kWrist]).norm();
  info.weights_sum_error =
      (a.skinning_weights.colwise().sum().array() - 1.0).abs().maxCoeff();
  info.regressor_sum_error =
      (a.joint_regressor.rowwise().sum().array() - 1.0).abs().maxCoeff();
  return info;
}

HandModelInfo HandModelInfoOfFile(const std::filesystem::path& path) {
  HandModelInfo info = DescribeHandModel(ReadHandMeshFile(path), path);
  info.file_bytes = FileBytes(path);
  return info;
}

HandModelInfo MakeStandInModel(HandSide side, const std::filesystem::path& out) {
  const HandMeshArrays arrays = StandInHandArrays(side);
  WriteHandMeshFile(out, arrays);
  HandModelInfo info = DescribeHandModel(arrays, out);
  info.file_bytes = FileBytes(out);
  return info;
}

void HandModelImportOptions::Check() const {
  if (python.empty()) ThrowUsage("--python is empty", "give the path of python3");
  if (posedirs != "auto" && posedirs != "half" && posedirs != "float32") {
    ThrowUsage("--posedirs " + posedirs + " is not auto, half or float32");
  }
  if (tips != "smplx" && tips != "manotorch" && !IsFiveIds(tips)) {
    ThrowUsage("--tips " + tips + " is not smplx, manotorch or five vertex ids",
               "e.g. --tips 744,320,443,554,671");
  }
}

std::string HandModelImportSummary::BriefReport() const {
  return fmt::format(
      "{} -> {}: {} hand, {} vertices, {} faces ({}), {} shape directions, {} PCA "
      "components, fingertip vertices {}{}; posedirs rounded to {} (a vertex moves "
      "by at most {:.3g} um). MANO's licence applies to the file.",
      input.filename().string(), model.path.string(), HandSideName(model.side),
      model.vertices, model.faces, model.closed ? "closed" : "open", model.shape,
      model.pca_components, fmt::join(model.tip_vertices, " "),
      model.side == HandSide::kLeft
          ? "; left shapedirs: " +
                std::string(model.left_shapedirs_fixed ? "x negated (vchoutas/smplx#48), "
                                                       : "kept, ") +
                left_shapedirs_reason
          : std::string(),
      half_pose_dirs ? "half precision" : "float32", 1e6 * posedirs_rounding_bound_m);
}

std::optional<HandSide> HandSideFromFileName(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  const bool right = name.find("RIGHT") != std::string::npos;
  const bool left = name.find("LEFT") != std::string::npos;
  if (right == left) return std::nullopt;
  return right ? HandSide::kRight : HandSide::kLeft;
}

HandModelImportSummary ImportManoModel(const std::filesystem::path& pickle,
                                       const std::filesystem::path& out,
                                       const HandModelImportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.Check();
  RequireInputFile(pickle,
                   "download MANO_RIGHT.pkl / MANO_LEFT.pkl from "
                   "mano.is.tue.mpg.de (models/)");
  if (!options.right_model.empty()) RequireInputFile(options.right_model);
  const std::optional<HandSide> side =
      options.side ? options.side : HandSideFromFileName(pickle);
  if (!side) {
    ThrowUsage(
        "the file name " + pickle.filename().string() + " does not say which hand it is",
        "give --side right or --side left");
  }
  const std::filesystem::path tools = options.tools_dir.empty()
                                          ? FindManoTools(options.executable_dir)
                                          : options.tools_dir;
  HandModelImportSummary summary;
  summary.input = pickle;
  summary.python = options.python;
  summary.script = tools / "import_mano.py";
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
  const std::filesystem::path converted =
      out.parent_path() /
      ("." + out.filename().string() + ".import-" + std::to_string(::getpid()));
  std::vector<std::string> arguments = {
      summary.script.string(),          pickle.string(), converted.string(), "--side",
      std::string(HandSideName(*side)), "--tips",        options.tips,
      "--posedirs",                     options.posedirs};
  if (options.keep_left_shapedirs) arguments.push_back("--keep-left-shapedirs");
  if (*side == HandSide::kLeft && !options.keep_left_shapedirs) {
    summary.right_model =
        options.right_model.empty() ? RightSibling(pickle) : options.right_model;
    if (!summary.right_model.empty()) {
      arguments.insert(arguments.end(), {"--right", summary.right_model.string()});
    }
  }
  const ProcessResult run = RunProcess(
      options.python, arguments,
      "install Debian's python3 and python3-numpy (scripts/setup.sh), or give --python");
  const std::string message = LastLine(run.standard_error);
  std::error_code ignored;
  if (run.exit_code != 0) {
    std::filesystem::remove(converted, ignored);
    switch (run.exit_code) {
      case kScriptBadInput: {  // "PICKLE: what": the location says PICKLE
        const std::string prefix = pickle.string() + ": ";
        ThrowBadInput(
            message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message,
            ErrorLocation(pickle.string()));
      }
      case kScriptIo:
        ThrowIo(message);
      case kScriptNoNumpy:
        ThrowIo(message, {}, "or give --python a Python 3 that has numpy");
      default:
        throw Error(ErrorKind::kInternal, summary.script.string() + " failed (exit " +
                                              std::to_string(run.exit_code) +
                                              "): " + message);
    }
  }
  HandMeshArrays arrays;
  try {
    arrays = ReadHandMeshFile(converted);
  } catch (...) {
    std::filesystem::remove(converted, ignored);
    throw;
  }
  std::filesystem::remove(converted, ignored);
  WriteHandMeshFile(out, arrays);
  try {
    const auto converter = nlohmann::json::parse(LastLine(run.standard_output));
    summary.left_shapedirs_reason = converter.value("left_shapedirs_reason", "");
    summary.posedirs_rounding_bound_m = converter.value("posedirs_rounding_bound_m", 0.0);
    summary.half_pose_dirs = converter.value("posedirs", std::string()) == "half";
  } catch (const nlohmann::json::exception&) {
    // the reason is informative only; the file itself carries the flag
  }
  summary.model = DescribeHandModel(arrays, out);
  summary.model.file_bytes = FileBytes(out);
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
