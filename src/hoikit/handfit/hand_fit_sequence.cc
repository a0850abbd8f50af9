// FitHandSequence: the four steps of hand_fit.h.
#include <chrono>
#include <cmath>
#include <limits>

#include "hoikit/core/error.h"
#include "hoikit/geometry/procrustes.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/handfit/fit_problem.h"
#include "hoikit/handfit/hand_fit.h"

namespace hoikit {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int NumKeypoints3d(const HandFitFrame& frame) {
  int n = 0;
  for (const auto& p : frame.keypoints3d) n += p.has_value();
  return n;
}

FittedHandFrame Unpack(const FitState& s, int i) {
  const FrameBlocks& b = s.blocks[i];
  FittedHandFrame f;
  f.global_rotation = Eigen::Vector3d(b[0], b[1], b[2]);
  const int n = s.options->space.hand_pose_size();
  f.hand_pose = Eigen::Map<const Eigen::VectorXd>(b.data() + 3, n);
  f.translation = Eigen::Vector3d(b[48], b[49], b[50]);
  return f;
}

Eigen::VectorXd ShapeVector(const FitState& s) {
  return Eigen::Map<const Eigen::VectorXd>(s.shape.data(), kFitShape);
}

// Step 1: rotation and wrist from the palm keypoints (wrist, thumb CMC, the four MCPs),
// or every triangulated keypoint when fewer than three palm keypoints are; the hand
// pose from `pose_from` (the previous frame) or the mean. False when no alignment.
bool Initialise(FitState& s, int i, const FrameBlocks* pose_from) {
  FrameBlocks& b = s.blocks[i];
  b.fill(0.0);
  if (pose_from)
    std::copy(pose_from->begin() + 3, pose_from->begin() + 48, b.begin() + 3);
  FittedHandFrame zero = Unpack(s, i);
  zero.global_rotation.setZero();
  zero.translation.setZero();
  const PosedHandMesh rest =
      PoseFittedHand(*s.model, s.options->space, ShapeVector(s), zero);
  const HandFitFrame& frame = (*s.frames)[i];
  for (const bool palm_only : {true, false}) {
    std::vector<int> used;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const bool palm = k == 0 || k == 1 || k == 5 || k == 9 || k == 13 || k == 17;
      if (frame.keypoints3d[k] && (palm || !palm_only)) used.push_back(k);
    }
    if (used.size() < 3) continue;
    Eigen::Matrix3Xd source(3, used.size()), target(3, used.size());
    for (std::size_t u = 0; u < used.size(); ++u) {
      source.col(u) = rest.keypoints[used[u]];
      target.col(u) = *frame.keypoints3d[used[u]];
    }
    AlignmentOptions rigid;
    rigid.estimate_scale = false;
    const std::optional<Sim3d> aligned = AlignPoints(source, target, rigid);
    if (!aligned) continue;
    // The model rotates about the wrist joint J0: v -> R (v - J0) + J0 + t.
    const Eigen::Vector3d j0 = rest.joints[0];
    const Eigen::Vector3d rotation = AngleAxisFromRotation(aligned->rotation);
    const Eigen::Vector3d t = aligned->translation - j0 + aligned->rotation * j0;
    for (int k = 0; k < 3; ++k) {
      b[k] = rotation(k);
      b[48 + k] = t(k);
    }
    return true;
  }
  return false;
}

// Pixels from observation o to the projection of keypoint x (rig frame); infinite
// behind the camera.
double ReprojectionPx(const FitCamera& c, const FitObservation& o,
                      const Eigen::Vector3d& x) {
  const Eigen::Vector3d p = c.rotation * x + c.translation;
  if (p.z() <= 0.0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d d = p.head<2>() / p.z() - o.normalised;
  return Eigen::Vector2d(c.fx * d.x(), c.fy * d.y()).norm();
}

// The data terms' masks before step 3: with remasking every observation, else the
// triangulation's mask; every triangulated keypoint.
void InitialMasks(FitState& s) {
  const std::vector<HandFitFrame>& frames = *s.frames;
  s.use_2d.resize(frames.size());
  s.use_3d.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    s.use_2d[i].resize(frames[i].observations.size());
    for (std::size_t j = 0; j < frames[i].observations.size(); ++j) {
      s.use_2d[i][j] = s.options->remask_sigmas > 0.0 || frames[i].observations[j].valid;
    }
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      s.use_3d[i][k] = frames[i].keypoints3d[k].has_value();
    }
  }
}

// Step 3 for frame i: the masks from its fitted keypoints. Returns how many entries
// changed.
int Remask(FitState& s, int i) {
  const HandFitOptions& o = *s.options;
  const PosedHandMesh mesh =
      PoseFittedHand(*s.model, o.space, ShapeVector(s), Unpack(s, i));
  const HandFitFrame& frame = (*s.frames)[i];
  int changed = 0;
  for (std::size_t j = 0; j < frame.observations.size(); ++j) {
    const FitObservation& ob = frame.observations[j];
    const char use =
        ReprojectionPx((*s.cameras)[ob.camera], ob, mesh.keypoints[ob.keypoint]) <
        o.remask_sigmas * o.sigma_2d_px;
    changed += use != s.use_2d[i][j];
    s.use_2d[i][j] = use;
  }
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const char use =
        frame.keypoints3d[k] && (mesh.keypoints[k] - *frame.keypoints3d[k]).norm() <
                                    o.remask_sigmas * o.sigma_3d_m;
    changed += use != s.use_3d[i][k];
    s.use_3d[i][k] = use;
  }
  return changed;
}

void Measure(const FitState& s, int i, const std::optional<ObjectSurface>& object,
             FittedHandFrame* f) {
  const PosedHandMesh mesh =
      PoseFittedHand(*s.model, s.options->space, ShapeVector(s), *f);
  f->keypoints = mesh.keypoints;
  const HandFitFrame& frame = (*s.frames)[i];
  double sum = 0.0;
  for (std::size_t j = 0; j < frame.observations.size(); ++j) {
    const FitObservation& o = frame.observations[j];
    const double px =
        ReprojectionPx((*s.cameras)[o.camera], o, mesh.keypoints[o.keypoint]);
    if (!s.use_2d[i][j] || !std::isfinite(px)) continue;
    sum += px;
    ++f->num_observations;
  }
  f->reprojection_px = f->num_observations > 0 ? sum / f->num_observations : 0.0;
  sum = 0.0;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    if (!s.use_3d[i][k]) continue;
    sum += (mesh.keypoints[k] - *frame.keypoints3d[k]).norm();
    ++f->num_keypoints3d;
  }
  f->keypoint3d_m = f->num_keypoints3d > 0 ? sum / f->num_keypoints3d : 0.0;
  if (object) {
    const std::vector<ContactPair> pairs =
        FindContactPairs(mesh.vertices, *object, s.options->contact_search_m, 0.002);
    f->penetration_m = PenetrationSum(mesh.vertices, pairs);
    for (const ContactPair& p : pairs) f->contact_vertices += p.attract;
  }
}

}  // namespace

HandFit FitHandSequence(const HandMeshModel& model, const std::vector<FitCamera>& cameras,
                        const std::vector<HandFitFrame>& frames,
                        const HandFitOptions& options,
                        const std::vector<std::optional<ObjectSurface>>& objects) {
  options.Check();
  options.space.Check(model);
  if (model.num_shape() != kFitShape) {
    ThrowBadInput("the hand model has " + std::to_string(model.num_shape()) +
                  " shape directions; the fit needs " + std::to_string(kFitShape));
  }
  if (!objects.empty() && objects.size() != frames.size()) {
    throw Error(ErrorKind::kInternal,
                "FitHandSequence: objects must be empty or one per frame");
  }
  const Clock::time_point start = Clock::now();
  FitState s;
  s.model = &model;
  s.cameras = &cameras;
  s.frames = &frames;
  s.options = &options;
  s.limits = DefaultAngleLimits(model);
  s.blocks.resize(frames.size());
  s.fitted.assign(frames.size(), false);
  if (options.fixed_shape.size() == kFitShape) {
    for (int i = 0; i < kFitShape; ++i) s.shape[i] = options.fixed_shape(i);
  }
  InitialMasks(s);
  HandFit fit;
  fit.summary.frames = static_cast<int>(frames.size());

  // Steps 1 and 2: sequential, warm-started.
  std::vector<int> fitted;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    if (NumKeypoints3d(frames[i]) < options.min_keypoints) {
      ++fit.summary.skipped;
      continue;
    }
    const bool warm = i > 0 && s.fitted[i - 1];
    if (!Initialise(s, i, warm ? &s.blocks[i - 1] : nullptr)) {
      ++fit.summary.skipped;
      continue;
    }
    s.fitted[i] = true;
    // Warm start: the previous frame's parameters compete with the alignment to this
    // frame's triangulated palm, which a wrong triangulation (a hand swap seen by half
    // the views) throws far; the start of lower cost (data and temporal terms) wins.
    std::vector<FrameBlocks> starts;
    if (warm) starts.push_back(s.blocks[i - 1]);
    fit.summary.iterations +=
        SolveFrames(s, {i}, false, options.max_iterations_frame, starts);
    fitted.push_back(i);
  }
  fit.summary.sequential_seconds = SecondsSince(start);

  // Steps 3 and 4: the validity mask from the model, then jointly over the sequence;
  // once more when the joint pass (with the shape) moved the mask. Without the joint
  // pass each frame is solved again with its mask.
  const int passes = options.remask_sigmas > 0.0 ? 2 : 1;
  for (int pass = 0; pass < passes && !fitted.empty(); ++pass) {
    int changed = 0;
    if (options.remask_sigmas > 0.0) {
      for (const int i : fitted) changed += Remask(s, i);
      s.remasked = true;
    }
    if (pass > 0 && changed == 0) break;
    if (options.joint) {
      fit.summary.iterations +=
          SolveFrames(s, fitted, options.estimate_shape, options.max_iterations_joint);
    } else if (options.remask_sigmas > 0.0) {
      for (const int i : fitted)
        fit.summary.iterations +=
            SolveFrames(s, {i}, false, options.max_iterations_frame);
    }
  }
  // Step 5: with the object.
  if (!objects.empty() && !fitted.empty()) {
    s.pairs.resize(frames.size());
    s.tips.resize(frames.size());
    for (int round = 0; round < options.contact_rounds; ++round) {
      for (const int i : fitted) {
        s.pairs[i].clear();
        s.tips[i].clear();
        if (!objects[i]) continue;
        const PosedHandMesh mesh =
            PoseFittedHand(model, options.space, ShapeVector(s), Unpack(s, i));
        s.pairs[i] =
            FindContactPairs(mesh.vertices, *objects[i], options.contact_search_m,
                             options.attraction_radius_m);
        if (options.use_tip_contact) {
          s.tips[i] = FindTipContacts(mesh.vertices, model.arrays().tip_vertices,
                                      *objects[i], options.tip_contact_radius_m);
        }
      }
      if (options.joint) {
        fit.summary.iterations +=
            SolveFrames(s, fitted, false, options.max_iterations_joint);
      } else {
        for (const int i : fitted)
          fit.summary.iterations +=
              SolveFrames(s, {i}, false, options.max_iterations_frame);
      }
    }
  }

  fit.shape = ShapeVector(s);
  fit.frames.resize(frames.size());
  for (const int i : fitted) {
    FittedHandFrame f = Unpack(s, i);
    Measure(s, i, objects.empty() ? std::nullopt : objects[i], &f);
    fit.frames[i] = std::move(f);
  }
  fit.summary.fitted = static_cast<int>(fitted.size());
  fit.summary.seconds = SecondsSince(start);
  return fit;
}

}  // namespace hoikit
