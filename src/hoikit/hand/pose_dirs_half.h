// Pose blend shapes in half precision: what makes the 778-vertex forward pass read half
// the bytes of float32 (mesh_blocks.h, mesh_block_sums.h).
//
// The rounding: posedirs (3V x 135) in blocks of kHandMeshBlockVertices vertices (48
// rows, as mesh_blocks.h groups them) and one pose feature; each group of 48 values
// shares a power-of-two scale s = 2^(e - 14), e = floor(log2 max |value|), and each
// value becomes s times an IEEE half (11 significant bits, to nearest, ties to even).
// Every value then still has up to 11 significant bits, and the largest ones lose at
// most 2^-12 of the group's largest magnitude. The result is exactly representable
// as a float32 (11 bits times a power of two), so the model keeps its float32
// posedirs array (mesh_model.h) holding these values: every path that reads them (the
// per-vertex formulas, Ceres' Jets, numpy's reference, tools/mano/lbs_reference.py)
// computes with the same numbers, and the fast pass stores them as 16-bit halves plus
// the scale and decodes them exactly (half -> float -> double with F16C).
//
// What it costs: a pose offset sum_p posedirs_vkp f_p moves by at most
// 2 sum_p |rounded_vkp - exact_vkp| per coordinate (|f_p| <= 2: entries of R - I); the
// importer prints that bound, over the vertices, as posedirs_rounding_bound_m
// (PoseDirsRoundingBound). Measured against the float64 arrays (pose_dirs_half_test.cc,
// tools/mano/import_mano_test.py), on dense random blend shapes, the least favourable
// case (every vertex moved by every feature, unlike a hand model's local ones):
//   2 mm per unit feature (MANO-sized): bound 156 um; largest movement over 1000 random
//     poses 4.6 um (every axis-angle component within +-0.3 rad), 11.7 um (+-1 rad);
//   1 cm per unit feature: bound 0.79 mm; 200 random poses 62 um.
// Against the model's own accuracy (MANO fits scans to millimetres) that is small, but
// not against the 0.01 mm to which hoikit prints mesh errors, so half precision is not
// imposed: `hoikit hand-model import --posedirs auto` (the default) rounds to half
// only when the bound is at most 10 um and keeps float32 otherwise (--posedirs half or
// float32 force one). The stand-in (standin_hand.h) is defined with half-precision
// posedirs: its few, local blend shapes are its own, the halves are the model.
//
// The forward pass on halves (mesh_block_sums.h, bench/hand_mesh_bench.cc, load ~10 on
// 2 cores): BM_Mesh/2 24-26 us against 28-31 us on float32 and 25.6-26.3 us for
// BM_StreamSum/32 (reading 1.26 MB of floats) in the same runs; no longer bound by
// memory but by the conversions and multiply-adds.
#pragma once

#include <cstdint>

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

// `x` rounded to IEEE half precision, to nearest (ties to even), with half's
// subnormals below 2^-14; |x| must be below 65520 (half's largest finite value rounds).
double RoundToHalf(double x);

// The rounding above of posedirs `exact` (3V x 135, metres per unit feature).
RowMatrixXf RoundPoseDirsToHalf(const RowMatrixXd& exact);

// How far `stored` posedirs can move a vertex from where `exact` ones put it, for any
// pose: the largest over vertices of the norm over its 3 coordinates of
// 2 sum_p |stored - exact| (metres; skinning, a blend of rotations, does not enlarge it).
double PoseDirsRoundingBound(const RowMatrixXd& exact, const RowMatrixXf& stored);

// The 16 bits of half `y` when `y` is exactly a half (RoundToHalf(y) == y), else false.
bool EncodeHalf(double y, std::uint16_t* bits);

}  // namespace hoikit
