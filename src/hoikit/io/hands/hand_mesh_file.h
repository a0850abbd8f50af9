// hoikit's hand mesh model file (.hkm): the arrays of a HandMeshModel (hand/mesh_model.h)
// in one small binary file, named and shaped as MANO's pickles name them, so numpy reads
// it in a dozen lines (tools/mano/hkm.py) and hoikit never needs MANO's pickle at run
// time. docs/formats.md "Hand mesh models" has the same description.
//
// Version 1, little-endian throughout:
//   offset  size  field
//   0       8     magic, the bytes "HOIKITHM"
//   8       4     uint32 version = 1
//   12      4     uint32 flags: bit 0 left hand; bit 1 MANO-derived (MANO's licence
//                 applies to the file); bit 2 MANO_LEFT's shapedirs x fixed on import
//   16      4     uint32 number of arrays (10)
//   20      4     uint32 description length N (at most 65536)
//   24      N     description, UTF-8 (free text: source file, tool)
//   then each array: uint8 name length L, L bytes of ASCII name, uint8 type (1 =
//   float64, 2 = int32, 3 = float32), uint8 number of dimensions D (1..3), D x uint32 dimensions,
//   then the values in C order (last index fastest). The file ends after the last one.
//
// The arrays, in any order, each exactly once (V vertices, F faces, S shape directions,
// C PCA components):
//   v_template        float64 (V, 3)       rest vertices, metres, model frame
//   faces             int32   (F, 3)       vertex ids, counter-clockwise from outside
//   J_regressor       float64 (16, V)      joints from vertices (dense; MANO's is sparse)
//   weights           float64 (V, 16)      skinning weights
//   parents           int32   (16)         kintree_table[0], -1 for the wrist: MANO's
//   shapedirs         float64 (V, 3, S)    metres per unit beta
//   posedirs          float32 (V, 3, 135)  metres per unit of (R_j - I)[a][b],
//                                          column 9 (j - 1) + 3 a + b; float32 as
//                                          smplx and manotorch hold them (MANO's
//                                          float64 rounded once on import: the bound
//                                          is in hand/mesh_model.h). A float64
//                                          posedirs (files written before) is read
//                                          rounded to float32.
//   hands_components  float64 (C, 45)      PCA pose basis, rows
//   hands_mean        float64 (45)         mean hand pose, radians
//   tip_vertices      int32   (5)          fingertip vertices, thumb..pinky
//
// Size: 1.7 MB for MANO (posedirs alone is 1.26 MB), 0.9 MB for the stand-in.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

inline constexpr std::string_view kHandMeshMagic = "HOIKITHM";
inline constexpr int kHandMeshFileVersion = 1;

// The file's bytes. Throws hoikit::Error (kBadInput, field = the array) when the
// arrays have a problem (FindHandMeshArraysIssue): a file is never written that its
// reader would refuse.
std::string EncodeHandMeshFile(const HandMeshArrays& arrays);

// Reads the bytes of a file; `path` names it in errors. Throws hoikit::Error
// (kBadInput) naming the file and, where there is one, the array: wrong magic (with a
// hint when it is a pickle), unknown version or flags, a truncated file or trailing
// bytes, an unknown, repeated or missing array, a wrong type, dimensions that do not
// agree with v_template or with MANO's structure, values out of range or not finite.
HandMeshArrays DecodeHandMeshFile(std::string_view bytes,
                                  const std::filesystem::path& path);

// Atomic write (core/atomic_file.h); throws as EncodeHandMeshFile, or Error (kIo).
void WriteHandMeshFile(const std::filesystem::path& path, const HandMeshArrays& arrays);

// Throws Error (kBadInput) when the file does not exist, (kIo) when it exists but cannot
// be read, else as DecodeHandMeshFile.
HandMeshArrays ReadHandMeshFile(const std::filesystem::path& path);

}  // namespace hoikit
