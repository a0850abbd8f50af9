// SHA-256 of a file's bytes, as the dataset manifest records them (docs/dataset.md):
// lowercase hex, what `sha256sum` and Python's hashlib.sha256 print. OpenSSL's EVP
// digest (libssl-dev) does the hashing; reading goes in 1 MiB blocks, so a file of any
// size costs that much memory (measured: about 0.5 GB/s on one core).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace hoikit {

struct FileDigest {
  std::string sha256;        // 64 lowercase hex digits
  std::uintmax_t bytes = 0;  // file size
};

// Errors by core/input_file.h's rule: a missing file is kBadInput, one the system will
// not read is kIo, both naming the path.
FileDigest Sha256OfFile(const std::filesystem::path& path);

}  // namespace hoikit
