// The interaction-fields stage (`hoikit interaction-fields`): the true interaction
// fields of seed 003 §A per frame from meshes and their rigid poses, written in the
// format `hoikit eval fields` reads (io/benchmarks/fields_file.h), so that predicted
// fields can be evaluated against them.
//
// Reads a PLY mesh per letter given (r, l, t, o: right hand, left hand, tool, target
// object; io/benchmarks/ply_reader.h, metres) and the poses CSV
// (io/benchmarks/mesh_poses_csv.h); every frame of the CSV must pose every mesh given.
// Hands are posed rigidly: articulated hands need per-frame vertices, which this stage
// does not read.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <string>

namespace hoikit {

struct InteractionFieldsOptions {
  std::map<char, std::filesystem::path> meshes;  // by letter r, l, t, o; at least two
  std::filesystem::path poses;                   // poses CSV
  std::filesystem::path out;                     // fields JSON written
  double clamp = std::numeric_limits<double>::infinity();  // metres (ARCTIC: 0.1)
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct InteractionFieldsSummary {
  int frames = 0;
  std::map<char, int> vertices;            // per mesh
  std::map<std::string, double> mean_m;    // per field: mean distance over all frames
  std::map<std::string, double> min_m;     // per field: smallest distance (contact)
  std::filesystem::path output;
  double seconds = 0.0;                    // field computation alone
};

// Throws hoikit::Error (bad input) naming the file: a mesh that cannot be read, a
// frame without a pose for a given mesh, no field computable (the pairs given share
// no field of §A).
InteractionFieldsSummary ComputeInteractionFieldFiles(const InteractionFieldsOptions& options);

}  // namespace hoikit
