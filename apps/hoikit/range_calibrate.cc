// hoikit range calibrate: a subject's palm from Algorithm 1's sequence (seed 000 §3.3)
// and, optionally, the paper models' SNN fitted on frames with known distances.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/ranging/detector_bias.h"
#include "range_common.h"

namespace hoikit::cli {
namespace {

// First hand of every line; malformed lines are errors here (a calibration must not
// silently lose frames).
std::vector<HandDetection> ReadHands(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowIo("cannot read", {path});
  KeypointLineReader reader(in, path);
  std::vector<HandDetection> hands;
  while (auto frame = reader.Next()) {
    hands.push_back(frame->hands.empty() ? HandDetection{} : frame->hands[0]);
  }
  return hands;
}

// One {"distance_m": d, "subject": k} per line; "subject" (whose hand, an integer) is
// optional and lets the detector-bias fit tell hands apart.
struct FitTruth {
  std::vector<double> distance;
  std::vector<int> hand;
};

FitTruth ReadDistances(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowIo("cannot read", {path});
  FitTruth t;
  std::string line;
  int n = 0;
  bool all_hands = true;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("distance_m") ||
        !j["distance_m"].is_number()) {
      ThrowBadInput("needs a numeric \"distance_m\"", {path, n, "distance_m"});
    }
    t.distance.push_back(j["distance_m"].get<double>());
    if (j.contains("subject") && !j["subject"].is_number_integer()) {
      ThrowBadInput("must be an integer (whose hand)", {path, n, "subject"});
    }
    all_hands = all_hands && j.contains("subject");
    t.hand.push_back(j.contains("subject") ? j["subject"].get<int>() : 0);
  }
  if (!all_hands) t.hand.clear();  // one population of hands
  return t;
}

}  // namespace

void AddRangeCalibrate(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "calibrate", "Subject palm (Algorithm 1) and optional SNN fit -> calibration JSON");
  struct Flags {
    std::string camera, keypoints, fit_keypoints, fit_truth, out, device;
    double distance = 0.0;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  sub->add_option("--camera", f->camera, "Intrinsics YAML")->required();
  sub->add_option("--keypoints", f->keypoints,
                  "Algorithm 1 sequence: the hand frontal, its box centred (JSON lines)")
      ->required();
  sub->add_option("--distance", f->distance,
                  "Metres from the lens to the frontal palm during the sequence")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--fit-keypoints", f->fit_keypoints,
                  "Frames with known distances for the SNN (JSON lines)");
  sub->add_option("--fit-truth", f->fit_truth,
                  "One {\"distance_m\": d} per --fit-keypoints line");
  sub->add_option("--device", f->device,
                  "Device orientation yaw,pitch,roll in degrees (intrinsic z-y-x)");
  sub->add_option("--out", f->out, "Calibration JSON to write")->required();
  sub->add_flag("--json", f->json, "Print a JSON summary");
  sub->callback([action, f] {
    *action = [f] {
      const Camera camera = ReadIntrinsicsYaml(f->camera).camera;
      RangingCalibrationFile file;
      if (f->fit_keypoints.empty() != f->fit_truth.empty()) {
        ThrowUsage("--fit-keypoints and --fit-truth go together");
      }
      DetectorBias bias;
      if (!f->fit_keypoints.empty()) {
        const std::vector<HandDetection> hands = ReadHands(f->fit_keypoints);
        const FitTruth truth = ReadDistances(f->fit_truth);
        if (hands.size() != truth.distance.size()) {
          ThrowBadInput("has " + std::to_string(truth.distance.size()) +
                            " distances for " + std::to_string(hands.size()) +
                            " keypoint lines",
                        {f->fit_truth});
        }
        std::vector<PalmObservation> obs;
        for (const HandDetection& h : hands) obs.push_back(ObservePalm(h, camera));
        file.paper = FitPaperRanging(obs, truth.distance,
                                     CameraAnglesFromDevice(ParseDevice(f->device)),
                                     AveragePalmTriangle());
        // hoikit's correction of the detector's size bias (detector_bias.h).
        bias = EstimateDetectorBias(obs, truth.distance, truth.hand);
      }
      file.subject = CalibratePalm(ReadHands(f->keypoints), camera, f->distance, {},
                                   bias.contraction_px);
      WriteRangingCalibration(f->out, file);
      const PalmCalibration& s = *file.subject;
      if (f->json) {
        nlohmann::json j = {{"out", f->out},
                            {"frames", s.frames},
                            {"side", std::string(HandSideName(s.side))},
                            {"sigma_m", s.triangle.sigma},
                            {"mu_m", s.triangle.mu},
                            {"eta_m", s.triangle.eta}};
        if (file.paper) {
          j["snn_degree"] = file.paper->snn->degree;
          j["detector_bias"] = {{"contraction_px", bias.contraction_px},
                                {"std_error_px", bias.std_error_px},
                                {"frames", bias.frames},
                                {"hands", bias.hands},
                                {"rejected", bias.rejected}};
        }
        std::printf("%s\n", j.dump(2).c_str());
      } else {
        std::printf(
            "%s hand from %d frames: sigma (5-17) %.1f mm, mu (0-17) %.1f mm, "
            "eta (0-5) %.1f mm",
            std::string(HandSideName(s.side)).c_str(), s.frames, 1e3 * s.triangle.sigma,
            1e3 * s.triangle.mu, 1e3 * s.triangle.eta);
        if (file.paper) {
          std::printf(
              "; SNN degree %d; detector contraction %.2f ± %.2f px (%d frames, %d "
              "hands)",
              file.paper->snn->degree, bias.contraction_px, bias.std_error_px,
              bias.frames, bias.hands);
        } else {
          std::printf("; no --fit-keypoints: detector size bias not corrected");
        }
        std::printf(" -> %s\n", f->out.c_str());
      }
      return 0;
    };
  });
}

}  // namespace hoikit::cli
