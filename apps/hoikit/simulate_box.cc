// hoikit simulate box: the acquisition box of seed 004 §4 with ground truth.
#include <memory>

#include "commands.h"
#include "common.h"

namespace hoikit::cli {

void AddSimulateBox(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand("box", "The acquisition box of seed 004 §4");
  auto out = std::make_shared<std::string>();
  sub->add_option("--out", *out, "Output session folder")->required();
  sub->callback([action, out] {
    *action = [out] { return 1; };  // replaced by the renderer (issue 2 §3)
  });
}

}  // namespace hoikit::cli
