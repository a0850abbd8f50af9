// hoikit interaction-fields: the true interaction fields of seed 003 §A from meshes and
// their poses per frame (pipeline/interaction_fields_stage.h), in the JSON that
// `hoikit eval fields` reads.
#include <cstdio>
#include <limits>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/interaction_fields_stage.h"
#include "hoikit/report/interaction_report.h"

namespace hoikit::cli {

int RunInteractionFields(int argc, char** argv) {
  CLI::App app("Interaction fields (seed 003 §A): per frame, for every vertex of one mesh "
               "the distance to the nearest vertex of another (rt, tr, lo, ol, to, ot)",
               "hoikit interaction-fields");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string right, left, tool, object, poses, out;
  double clamp = 0.0;
  bool json = false;
  app.add_option("--right", right, "Right-hand mesh r (PLY, metres)");
  app.add_option("--left", left, "Left-hand mesh l (PLY, metres)");
  app.add_option("--tool", tool, "Tool mesh t (PLY, metres)");
  app.add_option("--object", object, "Target-object mesh o (PLY, metres)");
  app.add_option("--poses", poses,
                 "Poses CSV: frame,mesh,tx,ty,tz,qw,qx,qy,qz (world_from_mesh, metres)")
      ->required();
  app.add_option("--out", out, "Fields JSON to write (hoikit eval fields reads it)")
      ->required();
  app.add_option("--clamp", clamp,
                 "Clamp distances at this many metres (ARCTIC: 0.1; default: none)")
      ->check(Above(0));
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    InteractionFieldsOptions options;
    if (!right.empty()) options.meshes['r'] = right;
    if (!left.empty()) options.meshes['l'] = left;
    if (!tool.empty()) options.meshes['t'] = tool;
    if (!object.empty()) options.meshes['o'] = object;
    options.poses = poses;
    options.out = out;
    if (clamp > 0.0) options.clamp = clamp;
    const InteractionFieldsSummary summary = ComputeInteractionFieldFiles(options);
    if (json) {
      std::printf("%s\n", InteractionFieldsJson(summary).dump(2).c_str());
    } else {
      PrintInteractionFields(summary, stdout);
    }
    return 0;
  });
}

}  // namespace hoikit::cli
