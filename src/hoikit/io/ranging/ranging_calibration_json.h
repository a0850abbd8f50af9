// The ranging calibration file written by `hoikit range calibrate` and read by
// `hoikit range` (docs/formats.md "Ranging calibration"): a JSON object with the
// subject's palm (Algorithm 1 of seed 000: σ, μ, η and hoikit's 3D palm layout) and,
// optionally, the paper models' fitted SNN and fusion weights.
//
//   {"format": "hoikit-ranging-calibration", "version": 1,
//    "subject": {"side": "right", "distance_m": 0.4, "frames": 61,
//                "sigma_m": 0.057, "mu_m": 0.076, "eta_m": 0.088,
//                "palm_layout_m": [[x, y, z], … 5],          (keypoints 0,5,9,13,17)
//                "detector_contraction_px": 3.5,   (optional, ranging/detector_bias.h)
//                "detector_bias_source": "fit"},   (optional: fit | online | none)
//    "paper": {"population_m": [σ, μ, η], "alpha_rad": 0.21, "beta_rad": 0.07,
//              "snn": {"degree": 3, "coefficients": [...], "centre": …,
//                      "half_range": …, "x_min": …, "x_max": …, "domain_margin": …,
//                      "rmse": …, "cv_rmse": …, "cv_rmse_by_degree": [...]},
//              "snn_rel_sigma": …, "triangle_rel_sigma": …,
//              "camera_pose_rel_sigma": …, "confidence_exponent": 4}}
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "hoikit/ranging/triangle_ranging.h"
#include "hoikit/ranging/virtual_hand.h"

namespace hoikit {

struct RangingCalibrationFile {
  std::optional<PalmCalibration> subject;
  std::optional<PaperRangingParams> paper;  // without `subject`
};

std::string RangingCalibrationToJson(const RangingCalibrationFile& file);
// Parses the text; errors (kBadInput) name `source` and the key.
RangingCalibrationFile ParseRangingCalibration(const std::string& text,
                                               const std::string& source);
// Atomic write / read (kBadInput when missing, kIo when unreadable or unwritable).
void WriteRangingCalibration(const std::filesystem::path& path,
                             const RangingCalibrationFile& file);
RangingCalibrationFile ReadRangingCalibration(const std::filesystem::path& path);

}  // namespace hoikit
