#include "hoikit/io/benchmarks/motion_csv.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {
namespace {

std::string JointColumn(int joint, char axis) {
  return "j" + std::to_string(joint) + "_" + axis;
}

}  // namespace

MotionFile ReadMotionCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"horizon", "frame", "tx", "ty", "tz", "r00", "r01", "r02", "r10",
                        "r11", "r12", "r20", "r21", "r22"});
  MotionFile out;
  out.source = table.source();
  while (table.HasColumn(JointColumn(out.joints, 'x'))) ++out.joints;
  if (out.joints == 0) {
    ThrowBadInput("no joint columns (j0_x, j0_y, j0_z, ...)",
                  {table.source(), table.header_line()});
  }
  for (int j = 0; j < out.joints; ++j) {
    table.RequireColumns({JointColumn(j, 'y'), JointColumn(j, 'z')});
  }
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    MotionFrame frame;
    frame.line = table.Line(row);
    frame.joints.resize(3, out.joints);
    for (int j = 0; j < out.joints; ++j) {
      for (int a = 0; a < 3; ++a) {
        frame.joints(a, j) = table.Double(row, JointColumn(j, "xyz"[a]));
      }
    }
    for (int a = 0; a < 3; ++a) {
      frame.translation[a] = table.Double(row, std::string("t") + "xyz"[a]);
      for (int b = 0; b < 3; ++b) {
        frame.rotation(a, b) =
            table.Double(row, "r" + std::to_string(a) + std::to_string(b));
      }
    }
    const std::pair<std::string, int> key{table.String(row, "horizon"),
                                          table.Int(row, "frame")};
    const auto [it, fresh] = out.frames.emplace(key, std::move(frame));
    if (!fresh) {
      ThrowBadInput("horizon " + key.first + " frame " + std::to_string(key.second) +
                        " appears twice (first on line " + std::to_string(it->second.line) +
                        ")",
                    table.Where(row, "frame"));
    }
  }
  if (out.frames.empty()) ThrowBadInput("no frames", {table.source()});
  return out;
}

}  // namespace hoikit
