// AprilGrid: Kalibr's calibration target, a grid of tag36h11 AprilTags (OpenCV's
// DICT_APRILTAG_36h11) whose every tag corner is an identified board corner, so that
// partial views are usable and the board's rotation is never ambiguous.
//
// Layout, frame and corner order are Kalibr's (its target generator
// kalibr_create_target_pdf and GridCalibrationTargetAprilgrid, read from Kalibr's
// sources and wiki "Calibration targets"):
// - `cols` x `rows` tags of side tag_m (the outer edge of the black border), the gap
//   between neighbouring tags spacing x tag_m; the tag pitch is
//   p = tag_m * (1 + spacing).
// - Tag id = cols * y + x for the tag in column x (from the left) and row y (from the
//   BOTTOM as printed): tag 0 is at the bottom-left.
// - Board frame: origin at the bottom-left corner of tag 0, x to the right, y UP as
//   printed, z = x cross y out of the printed face (towards whoever looks at it), unlike
//   the chessboard's and ChArUco's frames (y down, z into the board).
// - Corner id of tag (x, y)'s corner (i, j) (i = 0 left / 1 right, j = 0 bottom / 1 top)
//   is (2y + j) * 2cols + 2x + i, at (x * p + i * tag_m, y * p + j * tag_m, 0): the
//   corners form a 2cols x 2rows grid numbered row by row from the bottom.
// - Each tag has a black border of border_bits cells (Kalibr prints 2 and its detector
//   expects 2: "blackTagBorder"; the tag is 6 + 2 x border_bits cells wide) and four
//   black squares of side spacing x tag_m touching its corners diagonally, so every
//   tag corner is a chessboard-like X junction that cornerSubPix can refine.
// - The tags are printed upright (most significant code bit at the top-left cell as
//   printed), which is the orientation OpenCV's DICT_APRILTAG_36h11 draws and reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

namespace hoikit {

struct AprilGrid {
  int cols = 6;            // tags per row
  int rows = 6;            // tags per column
  double tag_m = 0.088;    // side of one tag, metres (Kalibr's tagSize)
  double spacing = 0.3;    // gap between tags over tag_m (Kalibr's tagSpacing)
  int border_bits = 2;     // black border cells of each tag (Kalibr: 2)

  static constexpr const char* kDictionary = "DICT_APRILTAG_36h11";
  static constexpr int kDataBits = 6;  // tag36h11: 6 x 6 data cells

  int NumTags() const { return cols * rows; }
  int NumCorners() const { return 4 * cols * rows; }
  double Pitch() const { return tag_m * (1.0 + spacing); }

  // Corner `id` in the board frame (see above).
  Eigen::Vector3d CornerInBoard(int id) const;
  // The corner ids of tag `tag` in OpenCV's marker corner order (top-left, top-right,
  // bottom-right, bottom-left as printed).
  std::array<int, 4> TagCornerIds(int tag) const;

  // "aprilgrid:COLSxROWS:TAG_M:SPACING", e.g. "aprilgrid:6x6:0.088:0.3".
  std::string ToString() const;
  // Parses ToString()'s form. Throws Error(kUsage) naming what is wrong (the form, more
  // tags than tag36h11 has, a spacing outside (0, 1]).
  static AprilGrid Parse(std::string_view text);
  // Throws Error(kBadInput) naming the field for the same mistakes.
  void Check() const;
};

}  // namespace hoikit
