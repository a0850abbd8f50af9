// What `hoikit rig convert` prints: what was read and written.
#pragma once

#include <cstdio>

#include "hoikit/pipeline/rig_convert_stage.h"

namespace hoikit {

void PrintRigConversion(const RigConvertSummary& summary, FILE* file);

}  // namespace hoikit
