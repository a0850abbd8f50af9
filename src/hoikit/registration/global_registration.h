// Object registration without an initial pose (seed 003 C.1 starts from a manual one):
// many starts, each solved by RegisterObject, scored by the objective, with the
// ambiguity of a symmetric object reported rather than hidden.
//
// Starts: the principal axes of the mesh's surface (area-weighted second moments) and
// of the marker set are matched in all 24 proper ways (every signed permutation of the
// axes with determinant +1: the axes' order and signs are not reliable from 14 points),
// the centroids made to coincide, and turned by k/(n+1) * 90 degrees about each axis.
// From each start a coarse ICP to the nearest vertices uses every marker (no alpha
// gate, since the start can be centimetres off); a start that leaves fewer than
// min_markers within alpha is dropped. The coarse poses are then screened, best first,
// by a short RegisterObject (the alpha gate) until refined_minima distinct minima are
// found, and the best of those are solved to convergence.
//
// Why distinct minima are counted: the ICP ends of one basin scatter by a vertex
// spacing (several degrees on the tool), more than distinct_rotation, so the eight
// best coarse poses could all be copies of two or three wrong basins (the tool's
// half-turn about its long axis; the box's face swaps), and the true basin was never
// refined. Under the objective the truth's minimum always scored better than the wrong
// poses returned (20 of 20 worlds per shape at 0.5 mm): the search, not the score, was
// at fault.
//
// Score: the gated least-squares cost with every marker counted, those outside the gate
// at alpha^2: sum_k min(r_k^2, alpha^2), r_k the residual of RegisterObject (metres).
// Gating alone would let a pose that keeps few markers win.
//
// Ambiguity: the distinct minima (rotations more than distinct_rotation apart, or the
// object's origin more than distinct_translation apart in the body frame) whose score
// exceeds the best by less than ambiguity_chi2 * sigma^2 (sigma^2 = best score /
// (used markers - 6), at least (10 um)^2) are alternatives: the data do not tell them
// from the best (minima within three of the best's 1 sigma of it count as the best
// found twice). A symmetric object (a box) gives one alternative per symmetry; the
// best is then arbitrary among them.
//
// Measured (bench/registration_bench.cc, Global, 14 markers, 0.5 mm, 20 worlds): the
// truth's basin is the best or (box, near-symmetric blob) an alternative in 60 of 60
// worlds; the errors left are the noise's (see registration_bound.h), ~0.2-0.5 s of
// CPU per registration on a loaded machine.
#pragma once

#include <vector>

#include "hoikit/registration/object_registration.h"

namespace hoikit {

struct GlobalRegistrationOptions {
  ObjectRegistrationOptions local;      // each start's solve
  double distinct_rotation = 0.0349;   // radians (2 degrees): minima further apart differ
  double distinct_translation = 0.002;  // metres: likewise for the object's origin
  double ambiguity_chi2 = 9.0;          // score margin, in units of sigma^2
  int turns_per_axis = 2;    // extra starts: turns of k/(n+1) * 90 deg about each axis
  int icp_iterations = 60;   // per start (coarse)
  // Coarse poses are screened by a short gated solve (3 rounds of 10 iterations), best
  // first, until refined_minima distinct minima are found or max_refinements poses have
  // been screened; the polished_minima best are then solved to convergence.
  int refined_minima = 24;
  int max_refinements = 64;
  int polished_minima = 8;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct GlobalRegistration {
  ObjectRegistration best;
  double score = 0.0;                         // metres^2, see above
  std::vector<ObjectRegistration> alternatives;  // as good as best, best first
  std::vector<double> alternative_scores;     // metres^2, same order
  int starts = 0;                             // starts tried
  int minima = 0;                             // distinct minima found
  bool ambiguous() const { return !alternatives.empty(); }
};

// The start poses (object_from_body) described above.
std::vector<Rigid3d> PrincipalAxisStarts(const TriangleMesh& mesh,
                                         const Eigen::Matrix3Xd& markers_in_body,
                                         int turns_per_axis);

// The score of a registration (see above), metres^2.
double GatedScore(const ObjectRegistration& fit, const ObjectRegistrationOptions& options);

// Throws hoikit::Error (bad input) when the mesh is not closed, a marker is not finite,
// there are fewer than min_markers markers, or no start keeps min_markers within alpha.
GlobalRegistration RegisterObjectGlobally(const MeshSurface& surface,
                                          const Eigen::Matrix3Xd& markers_in_body,
                                          const GlobalRegistrationOptions& options = {});

}  // namespace hoikit
