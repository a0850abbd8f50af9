// hoikit dataset export SESSION... --out DIR: one learning sample per session and
// rotation step with its inertial labels (seed 004 §2.1; pipeline/dataset_export_stage.h,
// docs/dataset.md).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/dataset_export_stage.h"
#include "hoikit/report/dataset_report.h"

namespace hoikit::cli {
namespace {

struct ExportArgs {
  std::vector<std::string> sessions;
  std::string out;
  bool truth = false;
  bool json = false;
};

int Export(const ExportArgs& args) {
  DatasetExportOptions options;
  options.out = args.out;
  options.use_truth = args.truth;
  const std::vector<std::filesystem::path> sessions(args.sessions.begin(),
                                                    args.sessions.end());
  const DatasetExportSummary summary = ExportDataset(sessions, options);
  if (args.json) {
    std::printf("%s\n", DatasetExportJson(summary).dump(2).c_str());
  } else {
    PrintDatasetExport(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddDatasetExport(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "export",
      "Write one sample per session and rotation step (images, rig, poses, contacts, "
      "forces, true mass, centre of mass and inertia in the object and box frames) as "
      "DIR/index.jsonl plus the files and a manifest of SHA-256 digests; into an "
      "existing export, add or update the sessions given (docs/dataset.md)");
  auto args = std::make_shared<ExportArgs>();
  sub->add_option("sessions", args->sessions,
                  "Session folders (after hoikit track); each is named by its folder's "
                  "name in the export")
      ->required();
  sub->add_option("--out", args->out,
                  "Export folder: new, empty, or an earlier export to extend (checked "
                  "against its manifest first)")
      ->required();
  sub->add_flag("--truth", args->truth,
                "Use the ground-truth poses and contacts of a synthetic session instead "
                "of results/ (default: results/, as hoikit track wrote them)");
  sub->add_flag("--json", args->json, "Print the summary as JSON");
  sub->callback([action, args] { *action = [args] { return Export(*args); }; });
}

}  // namespace hoikit::cli
