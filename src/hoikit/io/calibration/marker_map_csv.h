// Marker maps as CSV (docs/formats.md): a header, then one marker per row
//
//   id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3
//   0,-0.22,0.22,-0.25,...
//
// corners in ArUco order (top-left, top-right, bottom-right, bottom-left as seen
// facing the marker), metres, in the body's frame. A multi-part body (fingertips)
// adds a first column `part` naming the part whose frame the corners are in.
#pragma once

#include <filesystem>

#include "hoikit/markers/marker_map.h"

namespace hoikit {

// Reads a marker map. Errors (kBadInput) name file, line and column: missing column,
// a value that is not a finite number, a negative id, a duplicate id (naming the line
// of its first use), an empty part or one that is not a plain name (IsPlainName: a
// part names a frame of the pose files and a mesh file); a map with no markers is an
// error too. Extra columns are ignored. A missing file is bad input too
// (core/input_file.h).
MarkerMap ReadMarkerMapCsv(const std::filesystem::path& path);

// Writes atomically, with the `part` column when any marker has a part (then every
// marker must have one). Doubles are written exactly (shortest round-trip form).
void WriteMarkerMapCsv(const std::filesystem::path& path, const MarkerMap& map);

}  // namespace hoikit
