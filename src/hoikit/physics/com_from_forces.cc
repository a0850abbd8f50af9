#include "hoikit/physics/com_from_forces.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr const char* kComponents[4] = {"mass_kg", "com_along_m", "com_across_m",
                                        "com_height_m"};

int OpposingIndex(const GraspStep& step, const ComFromForcesOptions& o) {
  int thumb = -1;
  for (int i = 0; i < static_cast<int>(step.contacts.size()); ++i) {
    if (step.contacts[i].finger == o.opposing_contact) thumb = i;
  }
  const int fingers = static_cast<int>(step.contacts.size()) - (thumb >= 0 ? 1 : 0);
  if (thumb < 0 || fingers < 2) {
    ThrowBadInput("step " + std::to_string(step.step) + " has " +
                  (thumb < 0 ? "no '" + o.opposing_contact + "' contact"
                             : std::to_string(fingers) + " fingers besides '" +
                                   o.opposing_contact + "'") +
                  "; the estimate needs the opposing contact and two fingers or more");
  }
  return thumb;
}

// The finger frame over all steps (com_from_forces.h).
void FingerFrame(const std::vector<GraspStep>& steps, const ComFromForcesOptions& o,
                 Eigen::Matrix3d* axes, Eigen::Vector3d* origin) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;
  for (const GraspStep& step : steps) {
    const int thumb = OpposingIndex(step, o);
    for (int i = 0; i < static_cast<int>(step.contacts.size()); ++i) {
      if (i == thumb) continue;
      points.push_back(step.contacts[i].point_in_object);
      sum += points.back();
      normal += step.contacts[i].normal_in_object.normalized();
    }
  }
  *origin = sum / static_cast<double>(points.size());
  const Eigen::Vector3d height = -normal.normalized();
  const Eigen::Matrix3d project =
      Eigen::Matrix3d::Identity() - height * height.transpose();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = project * (p - *origin);
    scatter += d * d.transpose();
  }
  Eigen::Vector3d along =
      project *
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  if (along.norm() < 1e-9) TangentBasis(height, &along, nullptr);
  along.normalize();
  Eigen::Index largest = 0;
  along.cwiseAbs().maxCoeff(&largest);
  if (along(largest) < 0) along = -along;
  axes->col(0) = along;
  axes->col(1) = height.cross(along);
  axes->col(2) = height;
}

// Parameter columns: m, m c (3), then the thumb's shares along / across when
// proportional.
struct Columns {
  int along = -1, across = -1, count = 4;
};

Columns ParameterColumns(const ComFromForcesOptions& o) {
  Columns c;
  if (o.thumb_shear_along == ThumbShear::kProportional) c.along = c.count++;
  if (o.thumb_shear_across == ThumbShear::kProportional) c.across = c.count++;
  return c;
}

// One step's equations H theta = y with the covariance of y.
struct StepRows {
  Eigen::MatrixXd h;
  Eigen::VectorXd y;
  Eigen::MatrixXd cov;
};

StepRows BuildRows(const GraspStep& step, const ComFromForcesOptions& o,
                   const Eigen::Matrix3d& axes, const Eigen::Vector3d& origin,
                   const Columns& columns) {
  const int thumb = OpposingIndex(step, o);
  const Eigen::Vector3d along = axes.col(0), across = axes.col(1), normal = -axes.col(2);
  // Moment rows: about `along` (held by the thumb's shear across the line) and about
  // `across` (by its shear along the line), unless that shear is free.
  struct MomentRow {
    Eigen::Vector3d axis, shear;
    int column;  // of the shear's share, -1 when none is modelled
  };
  std::vector<MomentRow> moments;
  if (o.thumb_shear_across != ThumbShear::kFree)
    moments.push_back({along, across, columns.across});
  if (o.thumb_shear_along != ThumbShear::kFree)
    moments.push_back({across, along, columns.along});
  const int rows = 1 + static_cast<int>(moments.size());
  const int n = static_cast<int>(step.contacts.size());
  const Eigen::Vector3d& g = step.gravity_in_object;

  StepRows out;
  out.h = Eigen::MatrixXd::Zero(rows, columns.count);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(rows, n);  // d y / d N_i
  Eigen::VectorXd readings(n);
  Eigen::VectorXd moment_var = Eigen::VectorXd::Zero(rows);
  out.h(0, 0) = g.dot(normal);
  for (int i = 0; i < n; ++i) {
    const ContactReading& c = step.contacts[i];
    const Eigen::Vector3d ni = c.normal_in_object.normalized();
    const Eigen::Vector3d arm = c.point_in_object - origin;
    readings(i) = c.normal_n;
    b(0, i) = -ni.dot(normal);
    for (int k = 0; k < rows - 1; ++k) {
      b(1 + k, i) = -moments[k].axis.dot(arm.cross(ni));
      moment_var(1 + k) += c.normal_n * c.normal_n *
                           (o.contact_sigma_m * o.contact_sigma_m +
                            o.normal_sigma_rad * o.normal_sigma_rad * arm.squaredNorm());
    }
  }
  out.y = b * readings;
  const Eigen::Vector3d thumb_arm = step.contacts[thumb].point_in_object - origin;
  for (int k = 0; k < rows - 1; ++k) {
    const MomentRow& row = moments[k];
    // axis . ((c - o) x m g) = (m c) . (g x axis) - m axis . (o x g), with
    // m c = sum_j (m c_j) axes_j.
    out.h(1 + k, 0) = -row.axis.dot(origin.cross(g));
    for (int j = 0; j < 3; ++j) out.h(1 + k, 1 + j) = axes.col(j).dot(g.cross(row.axis));
    if (row.column >= 0) {
      // The thumb's shear t = -b (g . d) d along d, at its contact.
      out.h(1 + k, row.column) =
          row.axis.dot(thumb_arm.cross(-g.dot(row.shear) * row.shear));
    }
  }
  out.cov = o.reading_sigma_n * o.reading_sigma_n * b * b.transpose();
  out.cov.diagonal() += moment_var;
  out.cov.diagonal().array() += 1e-18;  // keeps a degenerate grasp factorisable
  return out;
}

std::string ShearText(ThumbShear shear) {
  switch (shear) {
    case ThumbShear::kNone:
      return "none";
    case ThumbShear::kProportional:
      return "an unknown fixed share of the weight's component";
    case ThumbShear::kFree:
      return "any (unknown)";
  }
  return "";
}

// RMS distance of the contacts from the finger frame's origin, metres.
double GraspSize(const std::vector<GraspStep>& steps, const Eigen::Vector3d& origin) {
  double sum = 0;
  int count = 0;
  for (const GraspStep& step : steps) {
    for (const ContactReading& c : step.contacts) {
      sum += (c.point_in_object - origin).squaredNorm();
      ++count;
    }
  }
  return count > 0 && sum > 0 ? std::sqrt(sum / count) : 1.0;
}

double MaxAngle(const std::vector<GraspStep>& steps) {
  double best = 0;
  for (std::size_t a = 0; a < steps.size(); ++a) {
    for (std::size_t b = a + 1; b < steps.size(); ++b) {
      const Eigen::Vector3d& ga = steps[a].gravity_in_object;
      const Eigen::Vector3d& gb = steps[b].gravity_in_object;
      best = std::max(best, std::atan2(ga.cross(gb).norm(), ga.dot(gb)));
    }
  }
  return best;
}

// The least-squares solution of the whitened design `a` theta = `b` in the determined
// subspace, its covariance, and what is determined.
struct Solution {
  Eigen::VectorXd theta;
  Eigen::MatrixXd cov;
  std::vector<bool> determined;
};

Solution Solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double length_m,
               const std::vector<std::string>& names, const ComFromForcesOptions& options,
               ComFromForces* out) {
  const int p = static_cast<int>(a.cols());
  // Physical units: kg for m and the thumb's shares, kg times the grasp's size for
  // m c, so that the condition number says how well the rotations excite the CoM.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(p);
  scale.segment<3>(1).setConstant(length_m);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a * scale.asDiagonal(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  int r = 0;
  while (r < sv.size() && sv(r) > options.rank_tolerance * sv(0) && sv(r) > 0) ++r;
  out->rank = r;
  if (r == p) out->condition_number = sv(0) / sv(p - 1);
  if (r > 0) out->determined_condition_number = sv(0) / sv(r - 1);
  const Eigen::MatrixXd vr = svd.matrixV().leftCols(r);
  const Eigen::VectorXd inv = sv.head(r).cwiseInverse();
  Solution s;
  s.theta = scale.asDiagonal() *
            (vr * (inv.asDiagonal() * (svd.matrixU().leftCols(r).transpose() * b)));
  s.cov = scale.asDiagonal() * vr * inv.array().square().matrix().asDiagonal() *
          vr.transpose() * scale.asDiagonal();
  const int dof = static_cast<int>(a.rows()) - r;
  if (dof > 0) {
    out->chi2_per_dof = (b - a * s.theta).squaredNorm() / dof;
    if (options.inflate_by_residual)
      out->covariance_scale = std::max(1.0, out->chi2_per_dof);
  }
  s.cov *= out->covariance_scale;
  for (int j = r; j < p; ++j) {  // the undetermined directions, by what they mix
    std::string text;
    for (int q = 0; q < p; ++q) {
      if (std::abs(svd.matrixV()(q, j)) > 0.05)
        text += (text.empty() ? "" : " ~ ") + names[q];
    }
    out->undetermined.push_back(text);
  }
  for (int j = 0; j < p; ++j) s.determined.push_back(vr.row(j).squaredNorm() > 1 - 1e-9);
  return s;
}

}  // namespace

const char* ThumbShearName(ThumbShear shear) {
  switch (shear) {
    case ThumbShear::kNone:
      return "none";
    case ThumbShear::kProportional:
      return "proportional";
    case ThumbShear::kFree:
      return "free";
  }
  return "none";
}

std::optional<ThumbShear> ThumbShearFromName(const std::string& name) {
  for (const ThumbShear s :
       {ThumbShear::kNone, ThumbShear::kProportional, ThumbShear::kFree}) {
    if (name == ThumbShearName(s)) return s;
  }
  return std::nullopt;
}

void ComFromForcesOptions::Check() const {
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, reading_sigma_n, reading_sigma_n > 0);
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, contact_sigma_m, contact_sigma_m >= 0);
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, normal_sigma_rad, normal_sigma_rad >= 0);
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, max_com_sigma_m, max_com_sigma_m > 0);
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, max_mass_sigma_rel, max_mass_sigma_rel > 0);
  HOIKIT_CHECK_OPTION(ComFromForcesOptions, rank_tolerance,
                      rank_tolerance > 0 && rank_tolerance < 1);
}

bool ComFromForces::AnyIdentifiable() const {
  return std::any_of(components.begin(), components.end(),
                     [](const EstimatedComponent& c) { return c.identifiable; });
}

std::optional<Eigen::Vector3d> ComFromForces::ComInObject() const {
  for (int j = 1; j < 4; ++j) {
    if (!components[j].identifiable) return std::nullopt;
  }
  return finger_axes *
         Eigen::Vector3d(components[1].value, components[2].value, components[3].value);
}

Eigen::Matrix3d ComFromForces::ComCovarianceInObject() const {
  return finger_axes * covariance.bottomRightCorner<3, 3>() * finger_axes.transpose();
}

ComFromForces EstimateComFromForces(const std::vector<GraspStep>& steps,
                                    const ComFromForcesOptions& options) {
  options.Check();
  ComFromForces out;
  out.contact_model =
      "point contacts; readings = normal forces; the fingers' friction "
      "in their plane; the '" +
      options.opposing_contact +
      "' contact's friction along the finger "
      "line: " +
      ShearText(options.thumb_shear_along) +
      "; across it: " + ShearText(options.thumb_shear_across);
  const Columns columns = ParameterColumns(options);
  out.parameters = {"m", "m*com_along", "m*com_across", "m*com_height"};
  if (columns.along >= 0) out.parameters.push_back("thumb_shear_along");
  if (columns.across >= 0) out.parameters.push_back("thumb_shear_across");
  out.steps = static_cast<int>(steps.size());
  out.rotation_span_rad = MaxAngle(steps);
  for (const char* name : kComponents) out.components.push_back({name, false, 0, 0, ""});
  if (steps.empty()) {
    for (EstimatedComponent& c : out.components) c.reason = "no steps";
    return out;
  }
  FingerFrame(steps, options, &out.finger_axes, &out.finger_origin);
  std::vector<StepRows> rows;
  for (const GraspStep& step : steps) {
    rows.push_back(BuildRows(step, options, out.finger_axes, out.finger_origin, columns));
    out.equations += static_cast<int>(rows.back().y.size());
  }
  Eigen::MatrixXd a(out.equations, columns.count);
  Eigen::VectorXd b(out.equations);
  int at = 0;
  for (const StepRows& r : rows) {  // whitened by each step's covariance
    const Eigen::LLT<Eigen::MatrixXd> llt(r.cov);
    const int m = static_cast<int>(r.y.size());
    a.middleRows(at, m) = llt.matrixL().solve(r.h);
    b.segment(at, m) = llt.matrixL().solve(r.y);
    at += m;
  }
  const Solution s =
      Solve(a, b, GraspSize(steps, out.finger_origin), out.parameters, options, &out);

  // (m, c) and their covariance by the delta method.
  const double m = s.theta(0);
  std::string common;
  if (!s.determined[0]) common = "the mass is not determined by these steps";
  if (common.empty() && !(m > 0)) {
    common = "the estimated mass is not positive (" + std::to_string(m) + " kg)";
  }
  if (!common.empty()) {
    for (EstimatedComponent& c : out.components) c.reason = common;
    return out;
  }
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(4, columns.count);
  jac(0, 0) = 1;
  for (int j = 0; j < 3; ++j) {
    jac(1 + j, 0) = -s.theta(1 + j) / (m * m);
    jac(1 + j, 1 + j) = 1 / m;
  }
  const Eigen::Matrix4d cov = jac * s.cov * jac.transpose();
  EstimatedComponent& mass = out.components[0];
  mass.sigma = std::sqrt(cov(0, 0));
  mass.identifiable = mass.sigma <= options.max_mass_sigma_rel * m;
  if (mass.identifiable) {
    mass.value = m;
  } else {
    mass.reason = "1-sigma " + std::to_string(mass.sigma) + " kg exceeds " +
                  std::to_string(100 * options.max_mass_sigma_rel) + " % of the mass";
  }
  for (int j = 0; j < 3; ++j) {
    EstimatedComponent& c = out.components[1 + j];
    if (!s.determined[1 + j]) {
      c.reason = "not determined: it trades off against the other parameters";
      for (const std::string& u : out.undetermined) {
        if (u.find(out.parameters[1 + j]) != std::string::npos)
          c.reason += " (" + u + ")";
      }
      continue;
    }
    c.sigma = std::sqrt(cov(1 + j, 1 + j));
    c.identifiable = mass.identifiable && c.sigma <= options.max_com_sigma_m;
    if (c.identifiable) {
      c.value = s.theta(1 + j) / m;
    } else {
      c.reason = !mass.identifiable
                     ? "needs the mass, which is not identifiable"
                     : "1-sigma " + std::to_string(1e3 * c.sigma) + " mm exceeds " +
                           std::to_string(1e3 * options.max_com_sigma_m) + " mm";
    }
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (out.components[i].identifiable && out.components[j].identifiable) {
        out.covariance(i, j) = cov(i, j);
      }
    }
  }
  return out;
}

}  // namespace hoikit
