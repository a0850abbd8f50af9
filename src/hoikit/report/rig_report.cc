#include "hoikit/report/rig_report.h"

#include <string>

namespace hoikit {

void PrintRigConversion(const RigConvertSummary& s, FILE* file) {
  std::string names;
  for (const std::string& name : s.cameras) names += (names.empty() ? "" : ", ") + name;
  std::fprintf(file, "read %s (%s): %zu cameras (%s)\n", s.in.string().c_str(),
               std::string(ToString(s.from)).c_str(), s.cameras.size(), names.c_str());
  std::fprintf(file, "wrote %s (%s)\n", s.out.string().c_str(),
               std::string(ToString(s.to)).c_str());
}

}  // namespace hoikit
