#include "hoikit/physics/com_from_forces.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// One step's equations H theta = y with the covariance of y.
struct StepRows {
  Eigen::MatrixXd h;
  Eigen::VectorXd y;
  Eigen::MatrixXd cov;
};

StepRows BuildRows(const GraspStep& step, const ComFromForcesOptions& o, int p) {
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
  // The fingers' plane.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < static_cast<int>(step.contacts.size()); ++i) {
    if (i == thumb) continue;
    origin += step.contacts[i].point_in_object / fingers;
    normal += step.contacts[i].normal_in_object.normalized();
  }
  normal.normalize();
  Eigen::Vector3d u, v;
  TangentBasis(normal, &u, &v);
  const Eigen::Vector3d& g = step.gravity_in_object;
  const bool moments = o.thumb_shear != ThumbShear::kFree;
  const int rows = moments ? 3 : 1;
  const int n = static_cast<int>(step.contacts.size());

  StepRows out;
  out.h = Eigen::MatrixXd::Zero(rows, p);
  out.y = Eigen::VectorXd::Zero(rows);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(rows, n);  // d y / d N_i
  Eigen::VectorXd moment_var = Eigen::VectorXd::Zero(rows);
  out.h(0, 0) = g.dot(normal);
  const Eigen::Vector3d axes[2] = {u, v};
  for (int i = 0; i < n; ++i) {
    const ContactReading& c = step.contacts[i];
    const Eigen::Vector3d ni = c.normal_in_object.normalized();
    const Eigen::Vector3d arm = c.point_in_object - origin;
    b(0, i) = -ni.dot(normal);
    for (int k = 0; k < rows - 1; ++k) {
      b(1 + k, i) = -axes[k].dot(arm.cross(ni));
      moment_var(1 + k) += c.normal_n * c.normal_n *
                           (o.contact_sigma_m * o.contact_sigma_m +
                            o.normal_sigma_rad * o.normal_sigma_rad * arm.squaredNorm());
    }
  }
  Eigen::VectorXd readings(n);
  for (int i = 0; i < n; ++i) readings(i) = step.contacts[i].normal_n;
  out.y = b * readings;
  for (int k = 0; k < rows - 1; ++k) {
    const Eigen::Vector3d& axis = axes[k];
    // axis . ((c - o) x m g) = (m c) . (g x axis) - m axis . (o x g)
    out.h(1 + k, 0) = -axis.dot(origin.cross(g));
    out.h.block<1, 3>(1 + k, 1) = g.cross(axis).transpose();
    if (o.thumb_shear == ThumbShear::kProportional) {
      const Eigen::Vector3d arm = step.contacts[thumb].point_in_object - origin;
      out.h(1 + k, 4) = axis.dot(arm.cross(-g.dot(u) * u));
      out.h(1 + k, 5) = axis.dot(arm.cross(-g.dot(v) * v));
    }
  }
  const double s2 = o.reading_sigma_n * o.reading_sigma_n;
  out.cov = s2 * b * b.transpose();
  out.cov.diagonal() += moment_var;
  out.cov.diagonal().array() += 1e-18;  // keeps a degenerate grasp factorisable
  return out;
}

std::vector<std::string> ParameterNames(ThumbShear shear) {
  std::vector<std::string> names = {"m", "m*com_x", "m*com_y", "m*com_z"};
  if (shear == ThumbShear::kProportional) {
    names.push_back("thumb_shear_u");
    names.push_back("thumb_shear_v");
  }
  return names;
}

std::string ContactModelText(const ComFromForcesOptions& o) {
  const std::string base =
      "point contacts; the fingers' friction in their plane; readings = normal forces; ";
  switch (o.thumb_shear) {
    case ThumbShear::kNone:
      return base + "'" + o.opposing_contact + "' pushes along its normal only";
    case ThumbShear::kProportional:
      return base + "'" + o.opposing_contact +
             "' also carries an unknown fixed share of the in-plane weight";
    case ThumbShear::kFree:
      return base + "'" + o.opposing_contact + "' may carry any friction";
  }
  return base;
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

ComFromForces EstimateComFromForces(const std::vector<GraspStep>& steps,
                                    const ComFromForcesOptions& options) {
  options.Check();
  ComFromForces out;
  out.contact_model = ContactModelText(options);
  out.parameters = ParameterNames(options.thumb_shear);
  out.steps = static_cast<int>(steps.size());
  out.rotation_span_rad = MaxAngle(steps);
  for (const char* name : {"mass_kg", "com_x_m", "com_y_m", "com_z_m"}) {
    out.components.push_back({name, false, 0.0, 0.0, ""});
  }
  if (steps.empty()) {
    for (EstimatedComponent& c : out.components) c.reason = "no steps";
    return out;
  }
  const int p = static_cast<int>(out.parameters.size());
  // Whitened, stacked equations.
  std::vector<StepRows> rows;
  for (const GraspStep& step : steps) rows.push_back(BuildRows(step, options, p));
  for (const StepRows& r : rows) out.equations += static_cast<int>(r.y.size());
  Eigen::MatrixXd a(out.equations, p);
  Eigen::VectorXd b(out.equations);
  int at = 0;
  for (const StepRows& r : rows) {
    const Eigen::LLT<Eigen::MatrixXd> llt(r.cov);
    const int m = static_cast<int>(r.y.size());
    a.middleRows(at, m) = llt.matrixL().solve(r.h);
    b.segment(at, m) = llt.matrixL().solve(r.y);
    at += m;
  }
  Eigen::VectorXd scale(p);
  for (int j = 0; j < p; ++j) {
    const double norm = a.col(j).norm();
    scale(j) = norm > 0 ? 1.0 / norm : 1.0;
  }
  const Eigen::MatrixXd scaled = a * scale.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  const int k = static_cast<int>(sv.size());
  while (out.rank < k && sv(out.rank) > options.rank_tolerance * sv(0) &&
         sv(out.rank) > 0) {
    ++out.rank;
  }
  const int r = out.rank;
  if (r == p) out.condition_number = sv(0) / sv(p - 1);
  if (r > 0) out.determined_condition_number = sv(0) / sv(r - 1);
  const Eigen::MatrixXd vr = svd.matrixV().leftCols(r);
  const Eigen::VectorXd inv = sv.head(r).cwiseInverse();
  const Eigen::VectorXd theta =
      scale.asDiagonal() *
      (vr * (inv.asDiagonal() * (svd.matrixU().leftCols(r).transpose() * b)));
  Eigen::MatrixXd cov = scale.asDiagonal() * vr *
                        inv.array().square().matrix().asDiagonal() * vr.transpose() *
                        scale.asDiagonal();
  const int dof = out.equations - r;
  if (dof > 0) {
    out.chi2_per_dof = (b - a * theta).squaredNorm() / dof;
    if (options.inflate_by_residual)
      out.covariance_scale = std::max(1.0, out.chi2_per_dof);
  }
  cov *= out.covariance_scale;
  // Undetermined directions, by the parameters they mix.
  for (int j = r; j < p; ++j) {
    const Eigen::VectorXd dir = svd.matrixV().col(j);
    std::string text;
    for (int q = 0; q < p; ++q) {
      if (std::abs(dir(q)) > 0.05)
        text += (text.empty() ? "" : " ~ ") + out.parameters[q];
    }
    out.undetermined.push_back(text);
  }
  std::vector<bool> determined(p);
  for (int j = 0; j < p; ++j) {
    const double in_row_space = vr.row(j).squaredNorm();  // |V_r^T e_j|^2
    determined[j] = in_row_space > 1 - 1e-9;
  }

  // (m, c) and their covariance by the delta method.
  EstimatedComponent& mass = out.components[0];
  const double m = theta(0);
  if (!determined[0]) {
    for (EstimatedComponent& c : out.components) {
      c.reason = "the mass is not determined by these steps";
    }
    return out;
  }
  mass.sigma = std::sqrt(cov(0, 0));
  if (!(m > 0)) {
    for (EstimatedComponent& c : out.components) {
      c.reason = "the estimated mass is not positive (" + std::to_string(m) + " kg)";
    }
    return out;
  }
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(4, p);
  jac(0, 0) = 1;
  for (int j = 0; j < 3; ++j) {
    jac(1 + j, 0) = -theta(1 + j) / (m * m);
    jac(1 + j, 1 + j) = 1 / m;
  }
  const Eigen::Matrix4d cov_mc = jac * cov * jac.transpose();
  mass.value = m;
  mass.identifiable = mass.sigma <= options.max_mass_sigma_rel * m;
  if (!mass.identifiable) {
    mass.reason = "1-sigma " + std::to_string(mass.sigma) + " kg exceeds " +
                  std::to_string(100 * options.max_mass_sigma_rel) + " % of the mass";
  }
  std::vector<int> kept = {0};
  for (int j = 0; j < 3; ++j) {
    EstimatedComponent& c = out.components[1 + j];
    if (!determined[1 + j]) {
      c.reason = "not determined: it trades off against the other parameters";
      for (const std::string& u : out.undetermined) {
        if (u.find(out.parameters[1 + j]) != std::string::npos)
          c.reason += " (" + u + ")";
      }
      continue;
    }
    kept.push_back(1 + j);
    c.sigma = std::sqrt(cov_mc(1 + j, 1 + j));
    c.identifiable = mass.identifiable && c.sigma <= options.max_com_sigma_m;
    if (c.identifiable) {
      c.value = theta(1 + j) / m;
    } else {
      c.reason = mass.identifiable
                     ? "1-sigma " + std::to_string(1e3 * c.sigma) + " mm exceeds " +
                           std::to_string(1e3 * options.max_com_sigma_m) + " mm"
                     : "needs the mass, which is not identifiable";
    }
  }
  for (const int i : kept) {
    for (const int j : kept) out.covariance(i, j) = cov_mc(i, j);
  }
  return out;
}

}  // namespace hoikit
