// hoikit dataset check DIR: every file of an export against its manifest's SHA-256
// digests (pipeline/dataset_export_stage.h, docs/dataset.md). Exit 3 when one differs.
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/dataset_export_stage.h"
#include "hoikit/report/dataset_report.h"

namespace hoikit::cli {
namespace {

struct CheckArgs {
  std::string dir;
  bool json = false;
};

int Check(const CheckArgs& args) {
  const DatasetCheckSummary summary = CheckDataset(args.dir);
  if (args.json) {
    std::printf("%s\n", DatasetCheckJson(summary).dump(2).c_str());
  } else {
    PrintDatasetCheck(summary, stdout);
  }
  if (summary.problems.empty()) return 0;
  std::fprintf(stderr,
               "hoikit dataset check: %s: %zu file(s) differ from manifest.json\n",
               args.dir.c_str(), summary.problems.size());
  return 3;
}

}  // namespace

void AddDatasetCheck(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "check", "Check an export's files against the SHA-256 digests of its manifest");
  auto args = std::make_shared<CheckArgs>();
  sub->add_option("dir", args->dir, "Export folder (hoikit dataset export --out)")
      ->required();
  sub->add_flag("--json", args->json, "Print the result as JSON");
  sub->callback([action, args] { *action = [args] { return Check(*args); }; });
}

}  // namespace hoikit::cli
