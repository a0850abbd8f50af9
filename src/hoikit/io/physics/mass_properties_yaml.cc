#include "hoikit/io/physics/mass_properties_yaml.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {

void WriteMassPropertiesYaml(const std::filesystem::path& path,
                             const ObjectMassProperties& p) {
  if (!(p.mass_kg > 0.0) || !std::isfinite(p.mass_kg)) {
    throw Error(ErrorKind::kInternal, "refusing to write a mass that is not positive",
                {path.string(), 0, "mass_kg"});
  }
  YamlWriter w(path);
  w.Comment(" mass properties of the test object: SI units, object frame");
  w.Double("mass_kg", p.mass_kg);
  w.Matrix("com_in_object", p.com_in_object);
  w.Matrix("inertia_about_com", p.inertia_about_com);
  w.Commit();
}

ObjectMassProperties ReadMassPropertiesYaml(const std::filesystem::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  ObjectMassProperties p;
  p.mass_kg = root.Double("mass_kg");
  if (!(p.mass_kg > 0.0)) root.Fail("mass_kg", "the mass must be positive");
  p.com_in_object = root.Matrix("com_in_object", 3, 1);
  p.inertia_about_com = root.Matrix("inertia_about_com", 3, 3);
  const Eigen::Matrix3d& i = p.inertia_about_com;
  if ((i - i.transpose()).norm() > 1e-9 * i.norm()) {
    root.Fail("inertia_about_com", "the inertia tensor must be symmetric");
  }
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  if (moments.minCoeff() < -1e-12 * std::max(1.0, moments.cwiseAbs().maxCoeff())) {
    root.Fail("inertia_about_com", "principal moments must not be negative");
  }
  return p;
}

}  // namespace hoikit
