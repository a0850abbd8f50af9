// PLY meshes, ASCII and binary (BOP's models).
#include "fuzz_harness.h"
#include "hoikit/io/benchmarks/ply_reader.h"

namespace hoikit::fuzz {

int FuzzPly(const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchFile({reinterpret_cast<const char*>(data), size}, ".ply");
  return Refusable([&] { ReadPly(path, 1e-3); });
}

}  // namespace hoikit::fuzz
