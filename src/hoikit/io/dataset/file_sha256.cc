#include "hoikit/io/dataset/file_sha256.h"

#include <openssl/evp.h>

#include <array>
#include <fstream>
#include <memory>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {

FileDigest Sha256OfFile(const std::filesystem::path& path) {
  RequireInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowCannotRead(path);
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(),
                                                                    &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
    throw Error(ErrorKind::kInternal, "OpenSSL could not start a SHA-256 digest");
  }
  FileDigest digest;
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    EVP_DigestUpdate(ctx.get(), block.data(), static_cast<std::size_t>(got));
    digest.bytes += static_cast<std::uintmax_t>(got);
  }
  if (in.bad()) ThrowIo("read failed", {path.string()});
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx.get(), md.data(), &length);
  static constexpr char kHex[] = "0123456789abcdef";
  for (unsigned int i = 0; i < length; ++i) {
    digest.sha256 += kHex[md[i] >> 4];
    digest.sha256 += kHex[md[i] & 15];
  }
  return digest;
}

}  // namespace hoikit
