#include "output_folder.h"

#include <string>
#include <system_error>

#include "hoikit/core/error.h"

namespace hoikit::cli {

namespace fs = std::filesystem;

void PrepareOutputFolder(const fs::path& out, bool force, const char* marker,
                         std::initializer_list<const char*> entries) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    ThrowUsage("--out '" + out.string() + "' exists and is not a folder");
  }
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec)) {
    if (!force) {
      ThrowUsage("output folder '" + out.string() + "' is not empty",
                 "choose an empty folder, or add --force to overwrite it");
    }
    if (fs::exists(out / marker, ec)) {
      for (const char* entry : entries) {
        fs::remove_all(out / entry, ec);
        if (ec) {
          ThrowIo("cannot remove '" + (out / entry).string() + "': " + ec.message(),
                  {(out / entry).string()});
        }
      }
    }
  }
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    ThrowIo("cannot create output folder '" + out.string() +
                "': " + (ec ? ec.message() : std::string("not a folder")),
            {out.string()}, "check the path and its permissions");
  }
}

}  // namespace hoikit::cli
