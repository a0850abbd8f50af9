// Surveyed points and their annotated pixels (seed 003 B.1), as CSV (io/base/csv.h):
//
//   points file, e.g. world.csv        per-camera pixels, e.g. pixels/<camera>.csv
//   id,x,y,z                           id,u,v
//   100,0.12,-0.05,0.31                100,812.4,433.9
//
// x, y, z in metres in the world frame; u, v in pixels ((0, 0) = the first pixel's
// centre, OpenCV's convention). Ids are non-negative integers, each once per file.
// See docs/formats.md.
#pragma once

#include <filesystem>
#include <vector>

#include "hoikit/calib/surveyed_pnp.h"

namespace hoikit {

// Errors (bad input) name the file, line and column: a missing column, a malformed or
// negative id, a repeated id (with the line of its first use), no rows.
std::vector<SurveyedPoint> ReadSurveyedPointsCsv(const std::filesystem::path& path);
std::vector<PointAnnotation> ReadPointAnnotationsCsv(const std::filesystem::path& path);

// Atomic writes (synthetic worlds, tests).
void WriteSurveyedPointsCsv(const std::filesystem::path& path,
                            const std::vector<SurveyedPoint>& points);
void WritePointAnnotationsCsv(const std::filesystem::path& path,
                              const std::vector<PointAnnotation>& annotations);

}  // namespace hoikit
