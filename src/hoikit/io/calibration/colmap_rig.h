// A rig as COLMAP's text model: cameras.txt (one camera per line) and images.txt (one
// image per camera, its pose), the layout of COLMAP's documentation ("Output format",
// Text format: cameras.txt, images.txt; read from colmap.github.io/format.html).
//
//   cameras.txt   CAMERA_ID MODEL WIDTH HEIGHT PARAMS...
//   images.txt    IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME
//                 POINTS2D (one line of X Y POINT3D_ID triples; empty here)
//
// Conventions, converted both ways:
// - The pose is world-to-camera: (QW, QX, QY, QZ) is the Hamilton unit quaternion and
//   (TX, TY, TZ) the translation of cam_from_world; hoikit's rig frame is COLMAP's world.
// - Pixels: COLMAP puts the centre of the top-left pixel at (0.5, 0.5), OpenCV and
//   hoikit at (0, 0): cx_colmap = cx + 0.5, cy_colmap = cy + 0.5.
// - Models: hoikit's OpenCV model is COLMAP's OPENCV (fx fy cx cy k1 k2 p1 p2) when
//   k3 = 0, FULL_OPENCV (+ k3 k4 k5 k6) otherwise; the rational model is FULL_OPENCV;
//   the fisheye model is OPENCV_FISHEYE (fx fy cx cy k1 k2 k3 k4). Reading also takes
//   PINHOLE, SIMPLE_PINHOLE, SIMPLE_RADIAL and RADIAL (exactly OpenCV models with
//   zero terms); other COLMAP models are refused with the model named.
// - NAME is the hoikit camera's name with ".png" (read back: its stem).
#pragma once

#include <filesystem>

#include "hoikit/camera/rig.h"

namespace hoikit {

// Writes `dir`/cameras.txt and `dir`/images.txt atomically (`dir` is created).
void WriteColmapRig(const std::filesystem::path& dir, const Rig& rig);

// Reads them back. A camera line with an unknown model or the wrong number of
// parameters, an image naming a missing camera, a camera no image uses: Error(kBadInput)
// naming the file, line and field.
Rig ReadColmapRig(const std::filesystem::path& dir);

}  // namespace hoikit
