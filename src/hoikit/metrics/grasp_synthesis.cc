#include "hoikit/metrics/grasp_synthesis.h"

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/metrics/contact_area.h"
#include "hoikit/metrics/interaction.h"

namespace hoikit {
namespace {

void RequireClosed(const TriangleMesh& mesh, const std::string& name) {
  if (!IsClosed(mesh)) {
    ThrowBadInput("the " + name + " mesh is not closed: the penetration tests need an inside");
  }
}

}  // namespace

void GraspSynthesisOptions::Check() const {
  if (!(contact_distance > 0.0)) ThrowUsage("contact_distance must be > 0 metres");
  if (!(pitch > 0.0)) ThrowUsage("pitch must be > 0 metres");
}

GraspSample EvaluateGraspSample(const TriangleMesh& hand, const TriangleMesh& tool,
                                const std::vector<TriangleMesh>& environment,
                                const GraspSynthesisOptions& options) {
  options.Check();
  RequireClosed(hand, "hand");
  RequireClosed(tool, "tool");
  for (std::size_t i = 0; i < environment.size(); ++i) {
    RequireClosed(environment[i], "environment " + std::to_string(i + 1));
  }
  InteractionOptions interaction;
  interaction.contact_distance = options.contact_distance;
  interaction.pitch = options.pitch;
  const InteractionResult with_tool = EvaluateInteraction(hand, tool, interaction);
  GraspSample sample;
  sample.contact = with_tool.contact;
  sample.penetration_volume = with_tool.penetration_volume;
  sample.penetration_depth = with_tool.penetration_depth;
  sample.contact_area = ContactArea(hand, tool, options.contact_distance);
  for (const TriangleMesh& other : environment) {
    if (EvaluateInteraction(hand, other, interaction).collision) {
      sample.collision = true;
      break;
    }
  }
  return sample;
}

GraspSynthesisSummary SummariseGrasps(const std::vector<GraspSample>& samples) {
  GraspSynthesisSummary s;
  s.samples = static_cast<int>(samples.size());
  if (samples.empty()) return s;
  for (const GraspSample& g : samples) {
    s.contact_ratio += g.contact ? 1.0 : 0.0;
    s.mean_penetration_volume += g.penetration_volume;
    s.collision_ratio += g.collision ? 1.0 : 0.0;
    s.mean_penetration_depth += g.penetration_depth;
    s.mean_contact_area += g.contact_area;
  }
  s.contact_ratio /= s.samples;
  s.mean_penetration_volume /= s.samples;
  s.collision_ratio /= s.samples;
  s.mean_penetration_depth /= s.samples;
  s.mean_contact_area /= s.samples;
  return s;
}

}  // namespace hoikit
