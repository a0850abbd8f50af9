// The hand model stages (`hoikit hand-model import | make-standin | info`): hoikit's
// hand mesh model files (.hkm, io/hands/hand_mesh_file.h) from a user's MANO pickle or
// from hoikit's stand-in (hand/standin_hand.h), and what a model file holds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

// What a model file holds, for `info` and the other stages' summaries.
struct HandModelInfo {
  std::filesystem::path path;
  std::string description;
  HandSide side = HandSide::kRight;
  HandMeshOrigin origin = HandMeshOrigin::kStandIn;
  bool left_shapedirs_fixed = false;
  int vertices = 0, faces = 0, shape = 0, pca_components = 0;
  std::array<int, kMeshTips> tip_vertices{};
  bool closed = false;  // every edge shared by two faces (an inside exists)
  // The rest mesh's bounding box (metres) and the rest wrist-to-middle-tip distance.
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  double wrist_to_middle_tip = 0.0;
  // Largest |sum - 1| over the skinning weights of a vertex and the regressor rows.
  double weights_sum_error = 0.0, regressor_sum_error = 0.0;
  std::int64_t file_bytes = 0;
};

HandModelInfo DescribeHandModel(const HandMeshArrays& arrays,
                                const std::filesystem::path& path);

// `hoikit hand-model info FILE`. Throws hoikit::Error as ReadHandMeshFile.
HandModelInfo HandModelInfoOfFile(const std::filesystem::path& path);

// `hoikit hand-model make-standin`: writes the stand-in for `side` to `out`.
HandModelInfo MakeStandInModel(HandSide side, const std::filesystem::path& out);

struct HandModelImportOptions {
  // The Python that runs tools/mano/import_mano.py: Debian's, with python3-numpy.
  std::filesystem::path python = "/usr/bin/python3";
  // The folder of import_mano.py; empty: FindManoTools(executable_dir).
  std::filesystem::path tools_dir;
  std::filesystem::path executable_dir;  // of the running hoikit, for FindManoTools
  // The hand; nullopt: from the file name (RIGHT / LEFT in it, as smplx decides).
  std::optional<HandSide> side;
  // Keep MANO_LEFT's shapedirs as released instead of negating their x components.
  bool keep_left_shapedirs = false;
  // MANO_RIGHT.pkl of the same release, for a left import: the x components are negated
  // only when they equal the right model's (the bug). Empty: the file beside the left
  // one with RIGHT for LEFT in its name, when it exists; else they are negated.
  std::filesystem::path right_model;
  // Fingertip vertices: "smplx" (744, 320, 443, 554, 671; HaMeR), "manotorch", or five
  // comma-separated vertex ids.
  std::string tips = "smplx";
  // posedirs rounded to "half" precision (hand/pose_dirs_half.h: the fast forward
  // pass), to "float32", or "auto": half when it moves no vertex by more than 10 um.
  std::string posedirs = "auto";

  // Throws hoikit::Error (kUsage) naming the option: an empty --python, --tips that is
  // neither smplx, manotorch nor five ids.
  void Check() const;
};

struct HandModelImportSummary {
  std::filesystem::path input;
  HandModelInfo model;  // of the file written
  std::filesystem::path python;
  std::filesystem::path script;
  std::filesystem::path right_model;  // compared with for a left import, if any
  std::string left_shapedirs_reason;  // why they were negated or not (the converter's)
  // posedirs are rounded on import, to half precision (hand/pose_dirs_half.h) or to
  // float32 (half_pose_dirs, the converter's choice): the largest change of any vertex
  // this can make for any pose, metres (the converter's 2 sum_p |stored - exact| per
  // coordinate).
  bool half_pose_dirs = false;
  double posedirs_rounding_bound_m = 0.0;
  double seconds = 0.0;

  // "MANO_RIGHT.pkl -> right.hkm: right hand, 778 vertices, ...".
  std::string BriefReport() const;
};

// The side a MANO file name says ("MANO_RIGHT.pkl" -> right), or nullopt.
std::optional<HandSide> HandSideFromFileName(const std::filesystem::path& path);

// Converts `pickle` with the Python tool, reads the result back with hoikit's reader
// (every check of io/hands/hand_mesh_file.h) and writes `out` atomically. Throws
// hoikit::Error: kUsage when the side is not given and the name does not say it;
// kBadInput naming the pickle when it does not exist, is not a MANO model or its arrays
// do not agree; kIo when Python, numpy or the tools are missing or a file exists but
// cannot be read, or cannot be written.
HandModelImportSummary ImportManoModel(const std::filesystem::path& pickle,
                                       const std::filesystem::path& out,
                                       const HandModelImportOptions& options);

}  // namespace hoikit
