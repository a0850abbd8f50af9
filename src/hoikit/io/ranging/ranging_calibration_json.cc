#include "hoikit/io/ranging/ranging_calibration_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

using nlohmann::json;

constexpr const char* kRangingFormat = "hoikit-ranging-calibration";

double Get(const json& j, const char* key, const std::string& source,
           const std::string& at) {
  if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>())) {
    ThrowBadInput("missing or not a finite number", {source, 0, at + key});
  }
  return j[key].get<double>();
}

std::vector<double> GetArray(const json& j, const char* key, const std::string& source,
                             const std::string& at) {
  if (!j.contains(key) || !j[key].is_array()) {
    ThrowBadInput("missing or not an array", {source, 0, at + key});
  }
  std::vector<double> v;
  for (const json& x : j[key]) {
    if (!x.is_number()) {
      // JSON has no infinity: a null marks a degree cross-validation could not try.
      if (x.is_null()) {
        v.push_back(INFINITY);
        continue;
      }
      ThrowBadInput("not a number", {source, 0, at + key});
    }
    v.push_back(x.get<double>());
  }
  return v;
}

}  // namespace

std::string RangingCalibrationToJson(const RangingCalibrationFile& file) {
  json j;
  j["format"] = kRangingFormat;
  j["version"] = 1;
  if (file.subject) {
    const PalmCalibration& s = *file.subject;
    json sj;
    sj["side"] = std::string(HandSideName(s.side));
    sj["distance_m"] = s.distance;
    sj["frames"] = s.frames;
    sj["sigma_m"] = s.triangle.sigma;
    sj["mu_m"] = s.triangle.mu;
    sj["eta_m"] = s.triangle.eta;
    sj["palm_layout_m"] = json::array();
    for (const auto& p : s.layout) sj["palm_layout_m"].push_back({p.x(), p.y(), p.z()});
    sj["detector_contraction_px"] = s.detector_contraction_px;
    sj["detector_bias_source"] = s.detector_bias_source;
    j["subject"] = sj;
  }
  if (file.paper) {
    const PaperRangingParams& p = *file.paper;
    json pj;
    pj["population_m"] = {p.population.sigma, p.population.mu, p.population.eta};
    pj["alpha_rad"] = p.angles.alpha;
    pj["beta_rad"] = p.angles.beta;
    if (p.snn) {
      const PolynomialModel& m = *p.snn;
      json cv = json::array();
      for (double v : m.cv_rmse_by_degree)
        cv.push_back(std::isfinite(v) ? json(v) : json());
      pj["snn"] = {{"degree", m.degree},
                   {"coefficients", m.coefficients},
                   {"centre", m.centre},
                   {"half_range", m.half_range},
                   {"x_min", m.x_min},
                   {"x_max", m.x_max},
                   {"domain_margin", m.domain_margin},
                   {"rmse", m.rmse},
                   {"cv_rmse", m.cv_rmse},
                   {"cv_rmse_by_degree", cv}};
    }
    pj["snn_rel_sigma"] = p.snn_rel_sigma;
    pj["triangle_rel_sigma"] = p.triangle_rel_sigma;
    pj["camera_pose_rel_sigma"] = p.camera_pose_rel_sigma;
    pj["confidence_exponent"] = p.confidence_exponent;
    j["paper"] = pj;
  }
  return j.dump(2) + "\n";
}

RangingCalibrationFile ParseRangingCalibration(const std::string& text,
                                               const std::string& source) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) ThrowBadInput("not a JSON object", {source});
  if (!j.contains("format") || j["format"] != kRangingFormat) {
    ThrowBadInput(
        std::string("not a ranging calibration (format must be \"") + kRangingFormat + "\")",
        {source, 0, "format"}, "write it with hoikit range calibrate");
  }
  RangingCalibrationFile file;
  if (j.contains("subject")) {
    const json& sj = j["subject"];
    PalmCalibration s;
    const auto side = sj.contains("side") && sj["side"].is_string()
                          ? ParseHandSide(sj["side"].get<std::string>())
                          : std::nullopt;
    if (!side)
      ThrowBadInput("must be \"left\" or \"right\"", {source, 0, "subject.side"});
    s.side = *side;
    s.distance = Get(sj, "distance_m", source, "subject.");
    s.frames = static_cast<int>(
        JsonInteger(JsonMember(sj, "frames", {source, 0, "subject"}),
                    {source, 0, "subject.frames"}, 0));
    s.triangle = {Get(sj, "sigma_m", source, "subject."),
                  Get(sj, "mu_m", source, "subject."),
                  Get(sj, "eta_m", source, "subject.")};
    if (!sj.contains("palm_layout_m") || !sj["palm_layout_m"].is_array() ||
        sj["palm_layout_m"].size() != 5) {
      ThrowBadInput("must be 5 points [x, y, z]", {source, 0, "subject.palm_layout_m"});
    }
    for (int k = 0; k < 5; ++k) {
      const json& p = sj["palm_layout_m"][k];
      if (!p.is_array() || p.size() != 3) {
        ThrowBadInput("must be [x, y, z]", {source, 0, "subject.palm_layout_m"});
      }
      for (int c = 0; c < 3; ++c) {
        if (!p[c].is_number())
          ThrowBadInput("not a number", {source, 0, "subject.palm_layout_m"});
        s.layout[k][c] = p[c].get<double>();
      }
    }
    // Optional (files written before the detector-bias correction lack it).
    if (sj.contains("detector_contraction_px")) {
      s.detector_contraction_px = Get(sj, "detector_contraction_px", source, "subject.");
    }
    if (sj.contains("detector_bias_source")) {
      const json& v = sj.at("detector_bias_source");
      if (!v.is_string() || (v != "fit" && v != "online" && v != "none")) {
        ThrowBadInput("must be \"fit\", \"online\" or \"none\"",
                      {source, 0, "subject.detector_bias_source"});
      }
      s.detector_bias_source = v.get<std::string>();
    }
    if (!(s.triangle.sigma > 0 && s.triangle.mu > 0 && s.triangle.eta > 0)) {
      ThrowBadInput("palm lengths must be positive", {source, 0, "subject"});
    }
    file.subject = s;
  }
  if (j.contains("paper")) {
    const json& pj = j["paper"];
    PaperRangingParams p;
    const std::vector<double> pop = GetArray(pj, "population_m", source, "paper.");
    if (pop.size() != 3)
      ThrowBadInput("must be [sigma, mu, eta]", {source, 0, "paper.population_m"});
    p.population = {pop[0], pop[1], pop[2]};
    p.angles = {Get(pj, "alpha_rad", source, "paper."),
                Get(pj, "beta_rad", source, "paper.")};
    if (pj.contains("snn")) {
      const json& sj = pj["snn"];
      PolynomialModel m;
      m.degree = static_cast<int>(JsonInteger(JsonMember(sj, "degree", {source, 0, "paper.snn"}),
                                              {source, 0, "paper.snn.degree"}, 0, 64));
      m.coefficients = GetArray(sj, "coefficients", source, "paper.snn.");
      if (m.degree < 0 || static_cast<int>(m.coefficients.size()) != m.degree + 1) {
        ThrowBadInput("needs degree + 1 coefficients",
                      {source, 0, "paper.snn.coefficients"});
      }
      m.centre = Get(sj, "centre", source, "paper.snn.");
      m.half_range = Get(sj, "half_range", source, "paper.snn.");
      m.x_min = Get(sj, "x_min", source, "paper.snn.");
      m.x_max = Get(sj, "x_max", source, "paper.snn.");
      m.domain_margin = Get(sj, "domain_margin", source, "paper.snn.");
      m.rmse = Get(sj, "rmse", source, "paper.snn.");
      m.cv_rmse = Get(sj, "cv_rmse", source, "paper.snn.");
      m.cv_rmse_by_degree = GetArray(sj, "cv_rmse_by_degree", source, "paper.snn.");
      p.snn = m;
    }
    p.snn_rel_sigma = Get(pj, "snn_rel_sigma", source, "paper.");
    p.triangle_rel_sigma = Get(pj, "triangle_rel_sigma", source, "paper.");
    p.camera_pose_rel_sigma = Get(pj, "camera_pose_rel_sigma", source, "paper.");
    p.confidence_exponent = Get(pj, "confidence_exponent", source, "paper.");
    file.paper = p;
  }
  return file;
}

void WriteRangingCalibration(const std::filesystem::path& path,
                             const RangingCalibrationFile& file) {
  WriteFileAtomic(path, RangingCalibrationToJson(file));
}

RangingCalibrationFile ReadRangingCalibration(const std::filesystem::path& path) {
  return ParseRangingCalibration(
      ReadWholeFile(path, "cannot read the ranging calibration"), path.string());
}

}  // namespace hoikit
