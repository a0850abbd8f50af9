// The cell patterns of ArUco markers, taken from OpenCV's predefined dictionaries, so
// the synthetic markers are exactly what cv::aruco detects.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/sim/scene.h"

namespace hoikit {

// Number of markers in a predefined dictionary ("DICT_4X4_250" -> 250). Throws
// Error(kUsage) for a name this function does not know (DICT_{4X4,5X5,6X6}_{50,100,
// 250,1000}).
int DictionarySize(const std::string& dictionary);

// The marker's cells including the one-cell black border, row-major from the top-left
// as printed: (bits + 2)^2 values, 1 = white. `cells` receives bits + 2.
std::vector<std::uint8_t> ArucoCells(const std::string& dictionary, int id, int* cells);

// A marker patch with top-left corner (u0, v0) and side `side` (metres) on a texture,
// with a white quiet zone `margin` (metres) around it.
MarkerPatch MakeMarkerPatch(const std::string& dictionary, int id, double u0, double v0,
                            double side, double margin);

}  // namespace hoikit
