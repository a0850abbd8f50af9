// The Ceres problem of the hand fit (hand_fit.h) over a window of frames: what the
// sequence procedure (hand_fit_sequence.cc) solves at each step. Internal to handfit.
#pragma once

#include <array>
#include <vector>

#include "hoikit/handfit/angle_limits.h"
#include "hoikit/handfit/fit_residuals.h"
#include "hoikit/handfit/hand_fit.h"

namespace hoikit {

// One frame's parameter blocks, contiguous: rotation 0..2, pose 3..47, translation
// 48..50.
using FrameBlocks = std::array<double, 3 + kMeshHandPoseDims + 3>;
inline double* RotationBlock(FrameBlocks& b) { return b.data(); }
inline double* PoseBlock(FrameBlocks& b) { return b.data() + 3; }
inline double* TranslationBlock(FrameBlocks& b) {
  return b.data() + 3 + kMeshHandPoseDims;
}

struct FitState {
  const HandMeshModel* model = nullptr;
  const std::vector<FitCamera>* cameras = nullptr;
  const std::vector<HandFitFrame>* frames = nullptr;
  const HandFitOptions* options = nullptr;
  AngleLimits limits;
  std::vector<FrameBlocks> blocks;  // one per frame (allocated once)
  std::vector<bool> fitted;         // frames with parameters
  std::array<double, kFitShape> shape{};
  std::vector<std::vector<ContactPair>> pairs;  // per frame; empty without objects
  std::vector<std::vector<TipContact>> tips;    // per frame; empty without objects
  // Per frame: which observations and triangulated keypoints the data terms use.
  std::vector<std::vector<char>> use_2d;
  std::vector<std::array<char, kNumHandKeypoints>> use_3d;
  bool remasked = false;  // the masks are the model's (step 3)
};

// Solves the frames `free_frames` (indices, ascending): their 2D/3D, angle and contact
// terms, and the temporal terms of every step or acceleration that touches a free
// frame and whose frames are all fitted (the others held constant). The shape is free
// when `shape_free` (with its prior). With one free frame and `starts`, the solve
// begins from the start (one of `starts` or the frame's current blocks) whose cost is
// lowest. Returns the iterations Ceres ran.
int SolveFrames(FitState& state, const std::vector<int>& free_frames, bool shape_free,
                int max_iterations, const std::vector<FrameBlocks>& starts = {});

}  // namespace hoikit
