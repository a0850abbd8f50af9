#include "hoikit/io/physics/mass_properties_truth_yaml.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace {

std::vector<int> ReadInts(const YamlNode& root, const std::string& key) {
  const cv::FileNode n = root.Child(key).node();
  if (!n.isSeq()) root.Fail(key, "expected a sequence of integers [ 1, 2, ... ]");
  std::vector<int> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const cv::FileNode e = n[static_cast<int>(i)];
    if (!e.isInt()) root.Fail(key, "element " + std::to_string(i) + " is not an integer");
    out.push_back(static_cast<int>(e));
  }
  return out;
}

}  // namespace

void WriteModularObjectTruthYaml(const std::filesystem::path& path,
                                 const ModularObjectTruth& truth) {
  YamlWriter w(path);
  w.Comment(
      " True mass properties of the modular test object (seed 004 §4.2), SI units,");
  w.Comment(" object frame (origin at the geometric centre, axes along the edges).");
  w.Double("mass_kg", truth.mass.mass_kg);
  w.Matrix("com_in_object", truth.mass.com_in_object);
  w.Matrix("inertia_about_com", truth.mass.inertia_about_com);
  w.Matrix("object_dims_m", truth.object_dims_m);
  w.Double("shell_mass_kg", truth.shell_mass_kg);
  w.Double("bar_mass_kg", truth.bar_mass_kg);
  w.Matrix("bar_dims_m", truth.bar_dims_m);
  cv::FileStorage& fs = w.fs();
  fs << "cavity_grid"
     << "[" << truth.cavities_x << truth.cavities_y << "]";
  fs << "filled_cavities"
     << "[";
  for (const int c : truth.filled_cavities) fs << c;
  fs << "]";
  if (!truth.filled_cavity_centres_m.empty()) {
    Eigen::MatrixXd centres(truth.filled_cavity_centres_m.size(), 3);
    for (std::size_t i = 0; i < truth.filled_cavity_centres_m.size(); ++i) {
      centres.row(i) = truth.filled_cavity_centres_m[i].transpose();
    }
    w.Matrix("filled_cavity_centres_m", centres);
  }
  w.Double("gravity_m_s2", truth.gravity_m_s2);
  w.Commit();
}

ModularObjectTruth ReadModularObjectTruthYaml(const std::filesystem::path& path) {
  ModularObjectTruth truth;
  truth.mass = ReadMassPropertiesYaml(path);
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  truth.object_dims_m = root.Matrix("object_dims_m", 3, 1);
  truth.shell_mass_kg = root.Double("shell_mass_kg");
  truth.bar_mass_kg = root.Double("bar_mass_kg");
  truth.bar_dims_m = root.Matrix("bar_dims_m", 3, 1);
  const std::vector<int> grid = ReadInts(root, "cavity_grid");
  if (grid.size() != 2 || grid[0] <= 0 || grid[1] <= 0) {
    root.Fail("cavity_grid", "expected two positive counts [ x, y ]");
  }
  truth.cavities_x = grid[0];
  truth.cavities_y = grid[1];
  truth.filled_cavities = ReadInts(root, "filled_cavities");
  for (const int c : truth.filled_cavities) {
    if (c < 0 || c >= grid[0] * grid[1]) {
      root.Fail("filled_cavities", "cavity " + std::to_string(c) + " is not in the grid");
    }
  }
  if (!truth.filled_cavities.empty()) {
    const Eigen::MatrixXd centres = root.Matrix(
        "filled_cavity_centres_m", static_cast<int>(truth.filled_cavities.size()), 3);
    for (Eigen::Index i = 0; i < centres.rows(); ++i) {
      truth.filled_cavity_centres_m.push_back(centres.row(i).transpose());
    }
  }
  truth.gravity_m_s2 = root.Double("gravity_m_s2");
  return truth;
}

}  // namespace hoikit
