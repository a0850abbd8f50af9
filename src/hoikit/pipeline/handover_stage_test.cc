#include <gtest/gtest.h>

#include "hoikit/pipeline/handover_stage.h"

namespace hoikit {
namespace {

TEST(HandoverStage, OptionsCheck) { HandoverStageOptions().Check(); }

}  // namespace
}  // namespace hoikit
