#include "hoikit/hand/mesh_block_sums.h"

#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/core/error.h"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define HOIKIT_X86_KERNELS 1
#endif

namespace hoikit {
namespace {

constexpr int kRows = kHandMeshBlockRows;
constexpr int kHands = kHandMeshBlockHands;

// The pieces of a block: its template and shape rows, and its pose blend shapes.
struct BlockView {
  const double* rest;  // (1 + S) x 48
  const float* pose;   // 135 x 48
  int num_shape;
  const std::uint16_t* half = nullptr;  // 135 x 48 halves, or null
  const double* scale = nullptr;        // 135: half's power of two per feature
};

BlockView View(const HandMeshBlocks& blocks, int block) {
  BlockView view{blocks.rest_of(block), blocks.pose_dirs_of(block), blocks.num_shape};
  if (blocks.has_half()) {
    view.half = blocks.pose_half_of(block);
    view.scale = blocks.pose_scale_of(block);
  }
  return view;
}

// acc += scale * d over a block's 48 rows. Not inlined: inside the loop over the
// features GCC interchanged the two loops into strided scalar code (4x slower).
template <typename Scalar>
[[gnu::noinline]] void AddRows(double* acc, double scale, const Scalar* d) {
  for (int r = 0; r < kRows; ++r) acc[r] += scale * static_cast<double>(d[r]);
}

void SumGeneric(const BlockView& b, const double* betas, const double* features,
                const int* active, int num_active, double* sums) {
  for (int r = 0; r < kRows; ++r) sums[r] = b.rest[r];
  for (int s = 0; s < b.num_shape; ++s) AddRows(sums, betas[s], b.rest + (1 + s) * kRows);
  for (int n = 0; n < num_active; ++n) {
    AddRows(sums, features[active[n]], b.pose + active[n] * kRows);
  }
}

void SumFourGeneric(const BlockView& b, const double* const betas[kHands],
                    const double* const features[kHands], double* const sums[kHands]) {
  for (int h = 0; h < kHands; ++h) {
    for (int r = 0; r < kRows; ++r) sums[h][r] = b.rest[r];
    for (int s = 0; s < b.num_shape; ++s) {
      const double* d = b.rest + (1 + s) * kRows;
      for (int r = 0; r < kRows; ++r) sums[h][r] += betas[h][s] * d[r];
    }
  }
  for (int p = 0; p < kMeshPoseFeatures; ++p) {
    double d[kRows];
    for (int r = 0; r < kRows; ++r) d[r] = static_cast<double>(b.pose[p * kRows + r]);
    for (int h = 0; h < kHands; ++h) {
      const double f = features[h][p];
      for (int r = 0; r < kRows; ++r) sums[h][r] += f * d[r];
    }
  }
}

void SkinGeneric(const HandMeshSkinningTransforms& transforms, const int* begin,
                 const int* joints, const double* values, int first, int count,
                 const double* sums, double* out) {
  for (int i = 0; i < count; ++i) {
    const int v = first + i;
    double m[16] = {};
    for (int n = begin[v]; n < begin[v + 1]; ++n) {
      const double* g = transforms.data() + 16 * joints[n];
      for (int e = 0; e < 16; ++e) m[e] += values[n] * g[e];
    }
    const double* x = sums + 3 * i;
    for (int k = 0; k < 3; ++k) {
      out[3 * v + k] = m[k] * x[0] + m[4 + k] * x[1] + m[8 + k] * x[2] + m[12 + k];
    }
  }
}

#ifdef HOIKIT_X86_KERNELS
// A vertex's transform as four vectors (three columns and the offset, each padded to
// four doubles); the posed position is their combination by the rest coordinates.
__attribute__((target("avx2,fma"))) void SkinAvx2(
    const HandMeshSkinningTransforms& transforms, const int* begin, const int* joints,
    const double* values, int first, int count, const double* sums, double* out) {
  for (int i = 0; i < count; ++i) {
    const int v = first + i;
    __m256d m[4] = {_mm256_setzero_pd(), _mm256_setzero_pd(), _mm256_setzero_pd(),
                    _mm256_setzero_pd()};
    for (int n = begin[v]; n < begin[v + 1]; ++n) {
      const double* g = transforms.data() + 16 * joints[n];
      const __m256d w = _mm256_set1_pd(values[n]);
      for (int c = 0; c < 4; ++c) m[c] = _mm256_fmadd_pd(w, _mm256_loadu_pd(g + 4 * c), m[c]);
    }
    const double* x = sums + 3 * i;
    __m256d p = _mm256_fmadd_pd(m[0], _mm256_set1_pd(x[0]), m[3]);
    p = _mm256_fmadd_pd(m[1], _mm256_set1_pd(x[1]), p);
    p = _mm256_fmadd_pd(m[2], _mm256_set1_pd(x[2]), p);
    alignas(32) double posed[4];
    _mm256_store_pd(posed, p);
    for (int k = 0; k < 3; ++k) out[3 * v + k] = posed[k];
  }
}

// The rest vertices plus the shape blend, the sums' start: 48 rows = 6 vectors of 8.
__attribute__((target("avx512f"), always_inline)) inline void StartAvx512(const BlockView& b,
                                                                          const double* betas,
                                                                          __m512d* acc) {
  for (int i = 0; i < kRows / 8; ++i) acc[i] = _mm512_loadu_pd(b.rest + 8 * i);
  for (int s = 0; s < b.num_shape; ++s) {
    const double* d = b.rest + (1 + s) * kRows;
    const __m512d x = _mm512_set1_pd(betas[s]);
    for (int i = 0; i < kRows / 8; ++i) {
      acc[i] = _mm512_fmadd_pd(x, _mm512_loadu_pd(d + 8 * i), acc[i]);
    }
  }
}

// The same start in 12 vectors of 4.
__attribute__((target("avx2,fma"), always_inline)) inline void StartAvx2(const BlockView& b,
                                                                         const double* betas,
                                                                         __m256d* acc) {
  for (int i = 0; i < kRows / 4; ++i) acc[i] = _mm256_loadu_pd(b.rest + 4 * i);
  for (int s = 0; s < b.num_shape; ++s) {
    const double* d = b.rest + (1 + s) * kRows;
    const __m256d x = _mm256_set1_pd(betas[s]);
    for (int i = 0; i < kRows / 4; ++i) {
      acc[i] = _mm256_fmadd_pd(x, _mm256_loadu_pd(d + 4 * i), acc[i]);
    }
  }
}

// GCC 12's avx512fintrin.h starts _mm512_cvtps_pd from an undefined vector and warns
// about it where it is inlined (GCC bug 105593; not our variable).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// 48 rows = 6 vectors of 8 doubles.
__attribute__((target("avx512f"))) void SumAvx512(const BlockView& b,
                                                  const double* betas,
                                                  const double* features,
                                                  const int* active, int num_active,
                                                  double* sums) {
  constexpr int kV = kRows / 8;
  __m512d acc[kV];
  StartAvx512(b, betas, acc);
  for (int n = 0; n < num_active; ++n) {
    const float* d = b.pose + active[n] * kRows;
    const __m512d x = _mm512_set1_pd(features[active[n]]);
    for (int i = 0; i < kV; ++i) {
      acc[i] = _mm512_fmadd_pd(x, _mm512_cvtps_pd(_mm256_loadu_ps(d + 8 * i)), acc[i]);
    }
  }
  for (int i = 0; i < kV; ++i) _mm512_storeu_pd(sums + 8 * i, acc[i]);
}

// 48 rows = 12 vectors of 4 doubles.
__attribute__((target("avx2,fma"))) void SumAvx2(const BlockView& b, const double* betas,
                                                 const double* features,
                                                 const int* active, int num_active,
                                                 double* sums) {
  constexpr int kV = kRows / 4;
  __m256d acc[kV];
  StartAvx2(b, betas, acc);
  for (int n = 0; n < num_active; ++n) {
    const float* d = b.pose + active[n] * kRows;
    const __m256d x = _mm256_set1_pd(features[active[n]]);
    for (int i = 0; i < kV; ++i) {
      acc[i] = _mm256_fmadd_pd(x, _mm256_cvtps_pd(_mm_loadu_ps(d + 4 * i)), acc[i]);
    }
  }
  for (int i = 0; i < kV; ++i) _mm256_storeu_pd(sums + 4 * i, acc[i]);
}

// Feature p's 48 halves times features[p] (and the group's scale), in float32, added
// to three vectors of 16 floats.
__attribute__((target("avx512f"), always_inline)) inline void AddHalves(
    const BlockView& b, const double* features, int p, __m512* part) {
  const std::uint16_t* d = b.half + p * kRows;
  const __m512 x = _mm512_set1_ps(static_cast<float>(features[p] * b.scale[p]));
  for (int i = 0; i < kRows / 16; ++i) {
    part[i] = _mm512_fmadd_ps(
        x, _mm512_cvtph_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(d + 16 * i))),
        part[i]);
  }
}

// AVX-512 on the halves, with each joint's nine features summed in float32 first
// (sixteen per instruction, no conversion to double per feature) and that sum added to
// the double accumulators once per joint: what makes it twice as fast as converting
// every half to a double. The cost is float32 rounding of the products and of the
// nine-term sums: at most 11 2^-24 sum_p |f_p posedirs_vp| per coordinate (f_p rounded
// to float, the product and up to nine additions, each a relative 2^-24), below 3e-7 m for
// MANO-sized random 2 mm blend shapes and ~1e-9 m as measured (mesh_vertices_test.cc).
__attribute__((target("avx512f"))) void SumAvx512Half(const BlockView& b,
                                                      const double* betas,
                                                      const double* features,
                                                      const int* active, int num_active,
                                                      double* sums) {
  constexpr int kV = kRows / 8;
  __m512d acc[kV];
  StartAvx512(b, betas, acc);
  for (int n = 0; n < num_active;) {
    const int joint = active[n] / 9;  // features 9 j .. 9 j + 8: joint j + 1's R - I
    int end = n;
    while (end < num_active && active[end] / 9 == joint) ++end;
    // Two sets of accumulators, alternate features: six independent chains of
    // multiply-adds hide their latency (three stalled the loop).
    __m512 even[kV / 2], odd[kV / 2];
    for (int i = 0; i < kV / 2; ++i) even[i] = odd[i] = _mm512_setzero_ps();
    for (; n + 1 < end; n += 2) {
      AddHalves(b, features, active[n], even);
      AddHalves(b, features, active[n + 1], odd);
    }
    if (n < end) AddHalves(b, features, active[n++], even);
    for (int i = 0; i < kV / 2; ++i) {
      const __m512 part = _mm512_add_ps(even[i], odd[i]);
      const __m256 lo = _mm512_castps512_ps256(part);
      const __m256 hi = _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(part), 1));
      acc[2 * i] = _mm512_add_pd(acc[2 * i], _mm512_cvtps_pd(lo));
      acc[2 * i + 1] = _mm512_add_pd(acc[2 * i + 1], _mm512_cvtps_pd(hi));
    }
  }
  for (int i = 0; i < kV; ++i) _mm512_storeu_pd(sums + 8 * i, acc[i]);
}

// AVX2 on the halves (F16C): each half converts to a float and then a double exactly,
// and the feature is multiplied by the group's power of two (exactly), so the sums are
// SumAvx2's to the last bit.
__attribute__((target("avx2,fma,f16c"))) void SumAvx2Half(const BlockView& b,
                                                         const double* betas,
                                                         const double* features,
                                                         const int* active,
                                                         int num_active, double* sums) {
  constexpr int kV = kRows / 4;
  __m256d acc[kV];
  StartAvx2(b, betas, acc);
  for (int n = 0; n < num_active; ++n) {
    const int p = active[n];
    const std::uint16_t* d = b.half + p * kRows;
    const __m256d x = _mm256_set1_pd(features[p] * b.scale[p]);
    for (int i = 0; i < kV / 2; ++i) {
      const __m256 f =
          _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(d + 8 * i)));
      acc[2 * i] = _mm256_fmadd_pd(x, _mm256_cvtps_pd(_mm256_castps256_ps128(f)), acc[2 * i]);
      acc[2 * i + 1] =
          _mm256_fmadd_pd(x, _mm256_cvtps_pd(_mm256_extractf128_ps(f, 1)), acc[2 * i + 1]);
    }
  }
  for (int i = 0; i < kV; ++i) _mm256_storeu_pd(sums + 4 * i, acc[i]);
}

// Four hands, all 48 rows at once: 24 accumulators and 6 converted vectors of the 32
// AVX-512 registers.
__attribute__((target("avx512f"))) void SumFourAvx512(
    const BlockView& b, const double* const betas[kHands],
    const double* const features[kHands], double* const sums[kHands]) {
  constexpr int kV = kRows / 8;
  __m512d acc[kHands][kV];
  for (int h = 0; h < kHands; ++h) StartAvx512(b, betas[h], acc[h]);
  for (int p = 0; p < kMeshPoseFeatures; ++p) {
    __m512d d[kV];
    for (int i = 0; i < kV; ++i) d[i] = _mm512_cvtps_pd(_mm256_loadu_ps(b.pose + p * kRows + 8 * i));
    for (int h = 0; h < kHands; ++h) {
      const __m512d x = _mm512_set1_pd(features[h][p]);
      for (int i = 0; i < kV; ++i) acc[h][i] = _mm512_fmadd_pd(x, d[i], acc[h][i]);
    }
  }
  for (int h = 0; h < kHands; ++h) {
    for (int i = 0; i < kV; ++i) _mm512_storeu_pd(sums[h] + 8 * i, acc[h][i]);
  }
}
#pragma GCC diagnostic pop
#endif

using SumFunction = void (*)(const BlockView&, const double*, const double*, const int*,
                             int, double*);
using SumFourFunction = void (*)(const BlockView&, const double* const*,
                                 const double* const*, double* const*);
using SkinFunction = void (*)(const HandMeshSkinningTransforms&, const int*, const int*,
                              const double*, int, int, const double*, double*);

struct Variant {
  SumFunction sum = SumGeneric;
  SumFunction sum_half = SumGeneric;  // on the halves when the blocks have them
  SumFourFunction four = SumFourGeneric;
  SkinFunction skin = SkinGeneric;
  std::string_view name = "generic";
};

// Every variant this CPU runs, best first.
std::vector<Variant> Available() {
  std::vector<Variant> variants;
#ifdef HOIKIT_X86_KERNELS
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2 && __builtin_cpu_supports("avx512f")) {
    variants.push_back({SumAvx512, SumAvx512Half, SumFourAvx512, SkinAvx2, "avx512"});
  }
  if (avx2) {
    const bool f16c = __builtin_cpu_supports("f16c");
    variants.push_back(
        {SumAvx2, f16c ? SumAvx2Half : SumAvx2, SumFourGeneric, SkinAvx2, "avx2"});
  }
#endif
  variants.push_back(Variant{});
  return variants;
}

Variant& Chosen() {
  static Variant variant = Available().front();
  return variant;
}

}  // namespace

void SumHandMeshBlock(const HandMeshBlocks& blocks, int block, const double* betas,
                      const double* features, const int* active, int num_active,
                      double* sums) {
  const BlockView view = View(blocks, block);
  (view.half ? Chosen().sum_half : Chosen().sum)(view, betas, features, active, num_active,
                                                 sums);
}

void SumHandMeshBlockFour(const HandMeshBlocks& blocks, int block,
                          const double* const betas[kHandMeshBlockHands],
                          const double* const features[kHandMeshBlockHands],
                          double* const sums[kHandMeshBlockHands]) {
  Chosen().four(View(blocks, block), betas, features, sums);
}

void SkinHandMeshVertices(const HandMeshSkinningTransforms& transforms,
                          const int* weight_begin, const int* weight_joints,
                          const double* weight_values, int first, int count,
                          const double* sums, double* out) {
  Chosen().skin(transforms, weight_begin, weight_joints, weight_values, first, count, sums,
                out);
}

std::string_view HandMeshBlockSumsVariant() { return Chosen().name; }

std::vector<std::string_view> AvailableHandMeshBlockSumsVariants() {
  std::vector<std::string_view> names;
  for (const Variant& v : Available()) names.push_back(v.name);
  return names;
}

void UseHandMeshBlockSumsVariant(std::string_view name) {
  for (const Variant& v : Available()) {
    if (v.name == name) {
      Chosen() = v;
      return;
    }
  }
  ThrowUsage("hand mesh kernels \"" + std::string(name) + "\" do not run on this CPU");
}

}  // namespace hoikit
