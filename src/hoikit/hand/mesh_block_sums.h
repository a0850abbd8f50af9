// The inner loops of the whole-mesh forward pass (mesh_vertices.cc): the 48 rest
// coordinates of one block of 16 vertices (mesh_blocks.h),
//
//   sums[r] = rest[r] + sum_s betas[s] shape[s][r] + sum_p features[p] pose_dirs[p][r],
//
// in double precision (each float blend shape converts to a double exactly); on a
// model with half-precision posedirs (pose_dirs_half.h) the AVX2 and AVX-512 kernels
// read the blocks' halves instead (F16C), AVX-512 summing each joint's nine features in
// float32 first (within 11 2^-24 sum_p |f_p posedirs_vp| of the double sums, ~1e-9 m
// measured; tools/mano/lbs_reference.py's agreement test runs the plain loops). This is
// where a pass spends its time: it streams the block's 26 KB of float pose blend shapes
// once. Then the skinning of its vertices. Written for three instruction sets, chosen once per process from what the CPU has: AVX-512
// (eight doubles per instruction), AVX2 with FMA (four), and plain loops for any other
// CPU or compiler (the skinning: AVX2 for both x86 variants). The variants differ only in the rounding of fused multiply-adds
// (~1e-16 m on a vertex).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "hoikit/hand/mesh_blocks.h"

namespace hoikit {

// One hand. Only the `num_active` pose features listed in `active` are added: a feature
// that is exactly zero (a joint at its rest rotation) adds nothing, so skipping it
// changes no sum. `sums` has kHandMeshBlockRows values.
void SumHandMeshBlock(const HandMeshBlocks& blocks, int block, const double* betas,
                      const double* features, const int* active, int num_active,
                      double* sums);

inline constexpr int kHandMeshBlockHands = 4;

// kHandMeshBlockHands hands at once, every pose feature: each float is loaded and
// converted once and used by all four hands (four times the arithmetic per byte of
// SumHandMeshBlock). sums[h] has kHandMeshBlockRows values.
void SumHandMeshBlockFour(const HandMeshBlocks& blocks, int block,
                          const double* const betas[kHandMeshBlockHands],
                          const double* const features[kHandMeshBlockHands],
                          double* const sums[kHandMeshBlockHands]);

// Skinning transforms padded for the kernels: joint j's G'_j (translation included) as
// 16 doubles, its rotation's three columns and its offset, each followed by a zero.
using HandMeshSkinningTransforms = std::array<double, 16 * kMeshJoints>;

// Skins the vertices first .. first + count - 1 (at most one block's 16) from their
// rest coordinates `sums` (3 count values, vertex by vertex): vertex v's transform is
// the sum of weight_values[n] G'_{weight_joints[n]} over n in weight_begin[v] ..
// weight_begin[v + 1] - 1 (HandMeshModel's nonzero weights), and its posed position
// (out[3 v + k]) that transform applied to its rest coordinates.
void SkinHandMeshVertices(const HandMeshSkinningTransforms& transforms,
                          const int* weight_begin, const int* weight_joints,
                          const double* weight_values, int first, int count,
                          const double* sums, double* out);

// "avx512", "avx2" or "generic": the variant this process runs (the best the CPU has).
std::string_view HandMeshBlockSumsVariant();
// The variants this CPU runs, best first, and a switch between them for tests and
// benchmarks (process-wide; not while another thread runs a pass). Throws
// hoikit::Error (kUsage) for a name that is not available.
std::vector<std::string_view> AvailableHandMeshBlockSumsVariants();
void UseHandMeshBlockSumsVariant(std::string_view name);

}  // namespace hoikit
