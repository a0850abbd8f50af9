// The device protocol's line parser (firmware/: framing, checksum, request fields,
// integer and real arguments). It reports by return value, never throws.
#include "fuzz_harness.h"
#include "hoikit_fw/line_frame.h"
#include "hoikit_fw/request.h"

namespace hoikit::fuzz {

int FuzzDeviceLine(const std::uint8_t* data, std::size_t size) {
  const char* line = reinterpret_cast<const char*>(data);
  std::size_t body = 0;
  const firmware::FrameStatus status = firmware::CheckFrame(line, size, &body);
  // The body of any line, framed or not, goes to the request parser too.
  if (status != firmware::FrameStatus::kOk) body = size;
  firmware::Request request;
  if (!firmware::ParseRequest(line, body, &request)) return 0;
  for (int i = 0; i < request.num_args && i < firmware::kMaxArgs; ++i) {
    std::int32_t n = 0;
    double x = 0.0;
    firmware::ParseInt(request.args[i], -1000000, 1000000, &n);
    firmware::ParseReal(request.args[i], -1e6, 1e6, &x);
  }
  return 0;
}

}  // namespace hoikit::fuzz
