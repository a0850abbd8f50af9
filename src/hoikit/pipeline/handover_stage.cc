#include "hoikit/pipeline/handover_stage.h"

#include <chrono>
#include <cstdio>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/handover/handover_session.h"
#include "hoikit/io/handover/object_classes_csv.h"
#include "hoikit/io/handover/truth_jsonl.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {

void HandoverStageOptions::Check() const { processing.Check(); }

namespace {

class Warnings {
 public:
  Warnings(HandoverStageSummary* summary, const HandoverStageCallbacks& callbacks)
      : summary_(summary), callbacks_(callbacks) {}
  void Add(const std::string& text) {
    ++summary_->warnings_total;
    if (static_cast<int>(summary_->warnings.size()) < HandoverStageSummary::kMaxWarnings) {
      summary_->warnings.push_back(text);
    }
    if (callbacks_.on_warning) callbacks_.on_warning(text);
  }

 private:
  HandoverStageSummary* summary_;
  const HandoverStageCallbacks& callbacks_;
};

std::filesystem::path SequenceDepth(const std::filesystem::path& session,
                                    const HandoverStageOptions& options,
                                    const HandoverSequenceFiles& sequence) {
  if (!options.use_depth) return {};
  if (!options.depth_dir.empty()) {
    std::error_code ec;
    const std::filesystem::path nested = options.depth_dir / sequence.name;
    return std::filesystem::is_directory(nested, ec) ? nested : options.depth_dir;
  }
  return sequence.depth.empty() ? std::filesystem::path() : session / sequence.depth;
}

}  // namespace

std::string HandoverStageSummary::BriefReport() const {
  char text[512];
  const int solves_skipped = frames - gated_frames;
  std::snprintf(text, sizeof text,
                "%zu sequences, %d frames (%d lines skipped); depth %d ok, %d missing, %d "
                "bad; gate hand-object on %d frames, keypoint model skipped on %d (%.0f %%), "
                "%d keypoint poses (%.0f us each); %.0f frames/s",
                sequences.size(), frames, skipped_lines, depth_ok, depth_missing, depth_bad,
                gated_frames, solves_skipped,
                frames > 0 ? 100.0 * solves_skipped / frames : 0.0, keypoint_solves,
                keypoint_us, frames_per_s);
  std::string out = text;
  if (accuracy) {
    std::snprintf(text, sizeof text,
                  "; state accuracy %.1f %%, transitions within %d frames (mean %.1f, %d "
                  "missed, %d spurious), gate recall %.1f %% precision %.1f %%",
                  100.0 * accuracy->state_accuracy, accuracy->latency.max_frames,
                  accuracy->latency.mean_frames, accuracy->latency.missed,
                  accuracy->latency.spurious, 100.0 * accuracy->gate_recall,
                  100.0 * accuracy->gate_precision);
    out += text;
  }
  return out;
}

HandoverStageSummary RunHandover(const std::filesystem::path& session,
                                 const HandoverStageOptions& options,
                                 const HandoverStageCallbacks& callbacks) {
  options.Check();
  const HandoverSessionFiles files = ReadHandoverSession(session);
  const Camera camera = ReadIntrinsicsYaml(session / files.camera).camera;
  const ObjectClasses classes = ReadObjectClassesCsv(
      options.objects_csv.empty() ? session / files.objects : options.objects_csv);
  HandoverProcessingOptions processing = options.processing;
  if (options.zone_from_session) processing.states.zone = files.zone;
  processing.Check();

  HandoverStageSummary summary;
  summary.out_dir = options.out_dir.empty() ? session / "handover" : options.out_dir;
  Warnings warnings(&summary, callbacks);
  HandoverEvaluation evaluation(classes);
  bool any_truth = false;
  double keypoint_seconds = 0.0;
  for (const HandoverSequenceFiles& sequence : files.sequences) {
    HandoverSequenceSummary s;
    s.name = sequence.name;
    SessionFrameSource source(session / sequence.detections,
                              SequenceDepth(session, options, sequence),
                              sequence.robot.empty() ? std::filesystem::path()
                                                     : session / sequence.robot,
                              camera.width, camera.height);
    for (const LineIssue& issue : source.robot_skipped()) warnings.Add(issue.message);
    HandoverProcessor processor(camera, classes, processing);
    std::vector<HandoverFrameResult> results;
    std::string frames_text, events_text;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      std::optional<HandoverInput> input;
      try {
        input = source.Next();
      } catch (const Error& e) {
        ++s.skipped_lines;
        warnings.Add(FormatError(e) + " (line skipped)");
        continue;
      }
      if (!input) break;
      if (input->depth_status == "ok") ++s.depth_ok;
      if (input->depth_status == "missing") ++s.depth_missing;
      if (input->depth_status == "bad") {
        ++s.depth_bad;
        warnings.Add(input->depth_message + " (frame processed without depth)");
      }
      const std::size_t known_unknown = processor.unknown_classes().size();
      HandoverFrameResult r = processor.Process(*input, source);
      r.sequence = sequence.name;
      if (processor.unknown_classes().size() > known_unknown) {
        warnings.Add(session.string() + "/" + sequence.detections + ": frame " +
                     std::to_string(r.frame) + ": " + r.pose_skipped +
                     ": the object gets no pose (reported once per class)");
      }
      ++s.frames;
      s.gated_frames += r.gate.decision == GateDecision::kHandObject;
      if (r.pose) {
        ++s.poses;
        s.poses_ok += r.pose->pose.ok();
        s.ambiguous += r.pose->pose.ambiguous;
      }
      frames_text += HandoverFrameToJson(r) + "\n";
      for (const HandoverEvent& e : r.step.events) {
        events_text += HandoverEventToJson(sequence.name, e) + "\n";
      }
      if (callbacks.on_frame) callbacks.on_frame(r);
      results.push_back(std::move(r));
    }
    summary.seconds += SecondsSince(start);
    keypoint_seconds += processor.keypoint_seconds();
    summary.keypoint_solves += processor.keypoint_solves();
    for (const std::string& c : processor.unknown_classes()) summary.unknown_classes.push_back(c);
    WriteFileAtomic(summary.out_dir / (sequence.name + ".jsonl"), frames_text);
    WriteFileAtomic(summary.out_dir / (sequence.name + "_events.jsonl"), events_text);
    std::error_code ec;
    if (!sequence.truth.empty() && std::filesystem::exists(session / sequence.truth, ec)) {
      evaluation.AddSequence(results, ReadTruthJsonl(session / sequence.truth));
      s.has_truth = any_truth = true;
    }
    summary.frames += s.frames;
    summary.skipped_lines += s.skipped_lines;
    summary.depth_ok += s.depth_ok;
    summary.depth_missing += s.depth_missing;
    summary.depth_bad += s.depth_bad;
    summary.gated_frames += s.gated_frames;
    summary.sequences.push_back(s);
  }
  if (any_truth) summary.accuracy = evaluation.Result();
  summary.frames_per_s = summary.seconds > 0.0 ? summary.frames / summary.seconds : 0.0;
  summary.keypoint_us =
      summary.keypoint_solves > 0 ? 1e6 * keypoint_seconds / summary.keypoint_solves : 0.0;
  return summary;
}

}  // namespace hoikit
