// The file names of the detection drawings of still images (`hoikit hands detect
// --images DIR --draw OUT`): one PNG per input image, never two inputs on one name.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

// For each image, in order: "<stem>.png"; images that share a stem (x.jpg, x.png) are
// told apart by their extension ("x_jpg.png", "x_png.png"), and a name that would
// still repeat another gets "_2", "_3", … before ".png".
std::vector<std::string> StillImageDrawingNames(
    const std::vector<std::filesystem::path>& images);

}  // namespace hoikit
