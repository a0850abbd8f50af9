#include "hoikit/io/physics/modular_object_yaml.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/physics/materials.h"
#include "hoikit/physics/mesh_mass.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using Densities = std::map<std::string, double>;

void RefuseUnknownKeys(const YamlNode& node, const std::vector<std::string>& known) {
  for (const std::string& key : node.Keys()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      node.Fail(key, "unknown key", "expected one of: " + list);
    }
  }
}

Eigen::VectorXd Numbers(const YamlNode& node, const std::string& key, int count) {
  const cv::FileNode n = node.Child(key).node();
  if (!n.isSeq() || static_cast<int>(n.size()) != count) {
    node.Fail(key,
              "expected a sequence of " + std::to_string(count) + " numbers [ a, ... ]");
  }
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) {
    const cv::FileNode e = n[i];
    if (!e.isInt() && !e.isReal()) {
      node.Fail(key, "element " + std::to_string(i) + " is not a number");
    }
    out(i) = static_cast<double>(e);
    if (!std::isfinite(out(i)))
      node.Fail(key, "element " + std::to_string(i) + " is not finite");
  }
  return out;
}

Eigen::Vector3d Vector3(const YamlNode& node, const std::string& key) {
  return Numbers(node, key, 3);
}

Densities ReadDensities(const YamlNode& root) {
  Densities out;
  if (!root.Has("materials")) return out;
  const YamlNode materials = root.Child("materials");
  for (const std::string& name : materials.Keys()) {
    const double density = materials.Double(name);
    if (!(density > 0)) {
      materials.Fail(name,
                     "density " + std::to_string(density) + " kg/m^3 is not positive");
    }
    out[name] = density;
  }
  return out;
}

Filling ReadFilling(const YamlNode& node, const Densities& densities) {
  Filling f;
  const bool weighed = node.Has("mass_kg"), material = node.Has("material");
  if (weighed == material) {
    node.Fail("", weighed ? "give mass_kg or material, not both"
                          : "needs mass_kg (weighed, kg) or material (a density)");
  }
  if (weighed) {
    f.mass_kg = node.Double("mass_kg");
    if (!(f.mass_kg > 0)) node.Fail("mass_kg", "the mass must be positive");
    return f;
  }
  f.material = node.String("material");
  const auto own = densities.find(f.material);
  if (own != densities.end()) {
    f.density_kg_m3 = own->second;
  } else if (const auto table = MaterialDensity(f.material)) {
    f.density_kg_m3 = *table;
  } else {
    node.Fail("material", "unknown material '" + f.material + "'",
              "known: " + MaterialNames() + "; or give its density under materials:");
  }
  return f;
}

ModularShell ReadShell(const YamlNode& root, const Densities& densities,
                       const fs::path& config_path, const fs::path& mesh_override,
                       bool repair_orientation) {
  const YamlNode node = root.Child("shell");
  RefuseUnknownKeys(node,
                    {"dims_m", "mass_kg", "material", "mesh", "repair_orientation"});
  ModularShell shell;
  shell.dims_m = Vector3(node, "dims_m");
  shell.filling = ReadFilling(node, densities);
  if (node.Has("repair_orientation")) {
    shell.repair_mesh_orientation = node.Int("repair_orientation") != 0;
  }
  shell.repair_mesh_orientation = shell.repair_mesh_orientation || repair_orientation;
  fs::path mesh_path = mesh_override;
  if (mesh_path.empty() && node.Has("mesh")) {
    mesh_path = node.String("mesh");
    if (mesh_path.is_relative()) mesh_path = config_path.parent_path() / mesh_path;
  }
  if (!mesh_path.empty()) {
    shell.mesh = ReadPly(mesh_path.string());
    MeshMassOptions options;
    options.repair_orientation = shell.repair_mesh_orientation;
    try {
      MeshMassProperties(*shell.mesh, options);
    } catch (const Error& e) {
      node.Fail("mesh", mesh_path.string() + ": " + e.message(), e.hint());
    }
  }
  return shell;
}

CavityGrid ReadCavities(const YamlNode& root) {
  const YamlNode node = root.Child("cavities");
  RefuseUnknownKeys(node, {"grid", "pitch_m", "centre_m", "void_dims_m"});
  CavityGrid grid;
  const Eigen::VectorXd counts = Numbers(node, "grid", 2);
  if (counts(0) != std::floor(counts(0)) || counts(1) != std::floor(counts(1)) ||
      counts.minCoeff() < 1 || counts.maxCoeff() > 1000) {
    node.Fail("grid", "expected two positive integers [ nx, ny ]");
  }
  grid.nx = static_cast<int>(counts(0));
  grid.ny = static_cast<int>(counts(1));
  grid.pitch_m = Numbers(node, "pitch_m", 2);
  if (node.Has("centre_m")) grid.centre_m = Vector3(node, "centre_m");
  if (node.Has("void_dims_m")) grid.void_dims_m = Vector3(node, "void_dims_m");
  return grid;
}

std::vector<ModularInsert> ReadInserts(const YamlNode& root, const Densities& densities) {
  std::vector<ModularInsert> inserts;
  if (!root.Has("inserts")) return inserts;
  const cv::FileNode list = root.Child("inserts").node();
  if (!list.isSeq()) root.Fail("inserts", "expected a sequence of { cavity: N, ... }");
  const bool default_dims = root.Has("insert_dims_m");
  const Eigen::Vector3d dims =
      default_dims ? Vector3(root, "insert_dims_m") : Eigen::Vector3d::Zero();
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    const YamlNode node(list[i], root.file(), "inserts[" + std::to_string(i) + "]");
    RefuseUnknownKeys(node, {"cavity", "material", "mass_kg", "dims_m"});
    ModularInsert insert;
    insert.cavity = node.Int("cavity");
    if (node.Has("dims_m")) {
      insert.dims_m = Vector3(node, "dims_m");
    } else if (default_dims) {
      insert.dims_m = dims;
    } else {
      node.Fail("dims_m", "missing key", "give dims_m here or insert_dims_m for all");
    }
    insert.filling = ReadFilling(node, densities);
    inserts.push_back(insert);
  }
  return inserts;
}

// Writing.
void WriteVector(cv::FileStorage& yaml, const std::string& key, const Eigen::VectorXd& v,
                 const fs::path& path) {
  yaml << key << "[:";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw Error(ErrorKind::kInternal, "refusing to write a non-finite value",
                  {path.string(), 0, key});
    }
    yaml << v(i);
  }
  yaml << "]";
}

void WriteFilling(cv::FileStorage& yaml, const Filling& f, Densities* own,
                  const fs::path& path) {
  if (f.Weighed()) {
    yaml << "mass_kg" << f.mass_kg;
    return;
  }
  if (!IsPlainName(f.material)) {
    throw Error(ErrorKind::kInternal, "material '" + f.material + "' is not a plain name",
                {path.string(), 0, "material"});
  }
  yaml << "material" << f.material;
  const auto table = MaterialDensity(f.material);
  if (table && *table == f.density_kg_m3) return;
  const auto [it, fresh] = own->emplace(f.material, f.density_kg_m3);
  if (!fresh && it->second != f.density_kg_m3) {
    throw Error(ErrorKind::kInternal,
                "material '" + f.material + "' is given two densities",
                {path.string(), 0, "materials"});
  }
}

}  // namespace

ModularObjectConfig ReadModularObjectYaml(const fs::path& path,
                                          const fs::path& mesh_override,
                                          bool repair_orientation) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  RefuseUnknownKeys(
      root, {"shell", "cavities", "insert_dims_m", "inserts", "cover", "materials"});
  const Densities densities = ReadDensities(root);
  ModularObjectConfig config;
  config.shell = ReadShell(root, densities, path, mesh_override, repair_orientation);
  config.cavities = ReadCavities(root);
  config.inserts = ReadInserts(root, densities);
  if (root.Has("cover")) {
    const YamlNode node = root.Child("cover");
    RefuseUnknownKeys(node, {"dims_m", "centre_m", "mass_kg", "material"});
    config.cover = ModularCover{Vector3(node, "dims_m"), Vector3(node, "centre_m"),
                                ReadFilling(node, densities)};
  }
  try {
    config.Check();
  } catch (const Error& e) {
    throw Error(ErrorKind::kBadInput, e.message(), {path.string(), 0, e.where().field},
                e.hint());
  }
  return config;
}

bool IsModularObjectYaml(const fs::path& path) {
  const YamlFile file(path);
  return YamlNode::Root(file).Has("shell");
}

void WriteModularObjectYaml(const fs::path& path, const ModularObjectConfig& config,
                            const fs::path& mesh_file) {
  if (config.shell.mesh && mesh_file.empty()) {
    throw Error(ErrorKind::kInternal, "a shell mesh needs the name of its PLY file",
                {path.string(), 0, "shell.mesh"});
  }
  YamlWriter w(path);
  w.Comment(" The modular test object (seed 004 §4.2), docs/physics.md. SI units;");
  w.Comment(" object frame: origin at the centre of the shell's bounding cuboid.");
  cv::FileStorage& yaml = w.fs();
  Densities own;
  yaml << "shell"
       << "{";
  WriteVector(yaml, "dims_m", config.shell.dims_m, path);
  WriteFilling(yaml, config.shell.filling, &own, path);
  if (config.shell.mesh) {
    yaml << "mesh" << mesh_file.string();
    yaml << "repair_orientation" << (config.shell.repair_mesh_orientation ? 1 : 0);
  }
  yaml << "}";
  const CavityGrid& grid = config.cavities;
  yaml << "cavities"
       << "{";
  yaml << "grid"
       << "[:" << grid.nx << grid.ny << "]";
  WriteVector(yaml, "pitch_m", grid.pitch_m, path);
  if (!grid.centre_m.isZero()) WriteVector(yaml, "centre_m", grid.centre_m, path);
  if (grid.HasVoids()) WriteVector(yaml, "void_dims_m", grid.void_dims_m, path);
  yaml << "}";
  // One size for all inserts goes once, as insert_dims_m. Block maps, not OpenCV's
  // flow maps ("{ cavity:0 }"), so that any YAML reader reads the file.
  const bool one_size = !config.inserts.empty() &&
                        std::all_of(config.inserts.begin(), config.inserts.end(),
                                    [&](const ModularInsert& i) {
                                      return i.dims_m == config.inserts.front().dims_m;
                                    });
  if (one_size) WriteVector(yaml, "insert_dims_m", config.inserts.front().dims_m, path);
  yaml << "inserts"
       << "[";
  for (const ModularInsert& insert : config.inserts) {
    yaml << "{"
         << "cavity" << insert.cavity;
    WriteFilling(yaml, insert.filling, &own, path);
    if (!one_size) WriteVector(yaml, "dims_m", insert.dims_m, path);
    yaml << "}";
  }
  yaml << "]";
  if (config.cover) {
    yaml << "cover"
         << "{";
    WriteVector(yaml, "dims_m", config.cover->dims_m, path);
    WriteVector(yaml, "centre_m", config.cover->centre_m, path);
    WriteFilling(yaml, config.cover->filling, &own, path);
    yaml << "}";
  }
  if (!own.empty()) {
    yaml << "materials"
         << "{";
    for (const auto& [name, density] : own) yaml << name << density;
    yaml << "}";
  }
  w.Commit();
}

}  // namespace hoikit
