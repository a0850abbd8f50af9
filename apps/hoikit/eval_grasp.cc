// hoikit eval grasp: the cooperative grasp-synthesis metrics of seed 003 §F (Con.R,
// Pen.V by 1 mm voxels, Col.R, penetration depth, contact area) of synthesised hand
// meshes grasping a tool (pipeline/eval_grasp_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/eval_grasp_stage.h"
#include "hoikit/report/eval_grasp_report.h"

namespace hoikit::cli {
namespace {

struct GraspArgs {
  EvalGraspInputs inputs;
  std::vector<std::string> hands;
  std::string tool, target, left_hand, poses;
  double pitch_mm = 1.0, contact_mm = 5.0;
  bool json = false;
};

int Run(GraspArgs& a) {
  for (const std::string& h : a.hands) a.inputs.hands.emplace_back(h);
  a.inputs.tool = a.tool;
  a.inputs.target = a.target;
  a.inputs.left_hand = a.left_hand;
  a.inputs.poses = a.poses;
  a.inputs.metric.pitch = a.pitch_mm * 1e-3;
  a.inputs.metric.contact_distance = a.contact_mm * 1e-3;
  const EvalGraspSummary summary = EvaluateGrasps(a.inputs);
  if (a.json) {
    std::printf("%s\n", EvalGraspJson(summary).dump(2).c_str());
  } else {
    PrintEvalGrasp(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalGrasp(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "grasp",
      "Grasp-synthesis plausibility of seed 003 F: contact ratio Con.R (hand in contact "
      "with the tool), interpenetration volume Pen.V (voxels inside both hand and tool), "
      "collision ratio Col.R (hand penetrating the target object or the left hand), "
      "penetration depth and contact area. Every mesh must be closed");
  auto a = std::make_shared<GraspArgs>();
  sub->add_option("--hand", a->hands,
                  "Right-hand mesh PLY files (metres): one per sample, or one shared by the "
                  "frames of --poses")
      ->required();
  sub->add_option("--object", a->tool, "The grasped tool's mesh PLY (metres)")->required();
  sub->add_option("--target", a->target,
                  "The target object's mesh PLY (environment of Col.R); default none");
  sub->add_option("--left-hand", a->left_hand,
                  "The left hand's mesh PLY (environment of Col.R); default none");
  sub->add_option("--poses", a->poses,
                  "Mesh poses CSV frame,mesh,tx,ty,tz,qw,qx,qy,qz (world_from_mesh, mesh "
                  "r hand, t tool, o target, l left hand; metres): every frame is a sample. "
                  "Default: no poses, all meshes in one frame, one sample per --hand");
  sub->add_option("--pitch", a->pitch_mm, "Voxel edge of Pen.V, mm (seed 003: 1)")
      ->capture_default_str();
  sub->add_option("--contact-distance", a->contact_mm,
                  "A hand vertex closer than this to a tool vertex is in contact, mm")
      ->capture_default_str();
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout (SI units)");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
