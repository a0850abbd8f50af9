// ArUco dictionaries by OpenCV's predefined names (as written in session.yaml), shared
// by the detector (pipeline/) and the renderer (sim/).
#pragma once

#include <string>

namespace hoikit {

// OpenCV's cv::aruco::PREDEFINED_DICTIONARY_NAME for `name` ("DICT_4X4_250", ...).
// Throws Error(kBadInput) naming the field aruco_dictionary when unknown.
int ArucoDictionaryId(const std::string& name);

// The number of markers of the dictionary `name` (DICT_6X6_1000 -> 1000,
// DICT_APRILTAG_36h11 -> 587) and their data bits per side (6). Throw as
// ArucoDictionaryId.
int ArucoDictionarySize(const std::string& name);
int ArucoDictionaryBits(const std::string& name);

}  // namespace hoikit
