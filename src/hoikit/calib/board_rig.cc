#include "hoikit/calib/board_rig.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hoikit/calib/board_rig_adjustment.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// Judges every shared moment of `adjustment` by its worst view (board_rig.h).
std::vector<BoardRigMoment> JudgeMoments(const std::vector<BoardRigCamera>& cameras,
                                         const RigAdjustment& adjustment,
                                         const BoardRigOptions& options) {
  std::map<std::string, BoardRigMoment> by_name;
  std::map<std::string, const RigViewFit*> worst_other;  // worst non-anchor view
  for (const RigViewFit& fit : adjustment.views) {
    BoardRigMoment& moment = by_name[fit.moment];
    moment.name = fit.moment;
    ++moment.num_cameras;
    const double alone = cameras[fit.camera].intrinsics.stats.rms_px;
    const double threshold =
        std::max(options.max_view_rms_factor * alone, options.min_disagreement_px);
    const double disagreement = fit.rms_px / threshold;
    if (moment.num_cameras == 1 || disagreement > moment.disagreement) {
      moment.camera = cameras[fit.camera].name;
      moment.rms_px = fit.rms_px;
      moment.alone_rms_px = alone;
      moment.disagreement = disagreement;
    }
    if (fit.anchor != fit.camera) {
      const RigViewFit*& other = worst_other[fit.moment];
      if (other == nullptr || fit.rms_px > other->rms_px) other = &fit;
    }
  }
  std::vector<BoardRigMoment> moments;
  for (auto& [name, moment] : by_name) {
    const RigViewFit* pair = worst_other.at(name);  // a shared moment has one
    const std::string& anchor = cameras[pair->anchor].name;
    moment.other = moment.camera == anchor ? cameras[pair->camera].name : anchor;
    moment.rotation_deg = pair->rotation_rad * 180.0 / M_PI;
    moment.translation_m = pair->translation_m;
    moments.push_back(moment);
  }
  return moments;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += names[i];
  }
  return out;
}

// "views of left and right do not show the same board pose: are they paired? ..."
std::string RejectionText(const std::vector<BoardRigMoment>& moments,
                          std::size_t num_disagreeing, const BoardRigOptions& options) {
  std::vector<std::string> cameras;
  for (const BoardRigMoment& m : moments) {
    if (m.disagreement <= 1.0) continue;
    for (const std::string& name : {m.other, m.camera}) {
      if (std::find(cameras.begin(), cameras.end(), name) == cameras.end()) {
        cameras.push_back(name);
      }
    }
  }
  std::string text = fmt::format(
      "views of {} do not show the same board pose: are they paired? {} of {} shared "
      "moments disagree (a view fits the rig worse than {:g} x its camera's RMS alone "
      "and {:g} px); the worst:",
      JoinNames(cameras), num_disagreeing, moments.size(), options.max_view_rms_factor,
      options.min_disagreement_px);
  const std::size_t shown = std::min<std::size_t>(3, num_disagreeing);
  for (std::size_t i = 0; i < shown; ++i) {
    const BoardRigMoment& m = moments[i];
    text += fmt::format(
        "{} moment {} ({}'s view {:.3g} px in the rig against {:.3g} px alone; the "
        "{}-from-{} pose {:.3g} deg and {:.3g} m from the rig's)",
        i == 0 ? "" : ";", m.name, m.camera, m.rms_px, m.alone_rms_px, m.camera, m.other,
        m.rotation_deg, m.translation_m);
  }
  return text;
}

void SortWorstFirst(std::vector<BoardRigMoment>* moments) {
  std::stable_sort(moments->begin(), moments->end(),
                   [](const BoardRigMoment& a, const BoardRigMoment& b) {
                     return a.disagreement > b.disagreement;
                   });
}

}  // namespace

void BoardRigOptions::Check() const {
  HOIKIT_CHECK_OPTION(BoardRigOptions, huber_px, huber_px > 0.0);
  HOIKIT_CHECK_OPTION(BoardRigOptions, max_iterations, max_iterations > 0);
  HOIKIT_CHECK_OPTION(BoardRigOptions, num_threads, num_threads >= 1);
  HOIKIT_CHECK_OPTION(BoardRigOptions, max_view_rms_factor, max_view_rms_factor >= 1.0);
  HOIKIT_CHECK_OPTION(BoardRigOptions, min_disagreement_px, min_disagreement_px >= 0.0);
}

int BoardRigSummary::NumMomentsLeftOut() const {
  return static_cast<int>(std::count_if(moments.begin(), moments.end(),
                                        [](const BoardRigMoment& m) { return !m.used; }));
}

BoardRigSummary CalibrateBoardRig(const std::vector<BoardRigCamera>& cameras,
                                  const CalibrationBoard& board,
                                  const BoardRigOptions& options) {
  options.Check();
  board.Check();
  if (cameras.size() < 2) ThrowBadInput("a shared-board rig needs at least two cameras");
  std::set<std::string> left_out;
  std::vector<BoardRigMoment> dropped;  // judged when they were left out
  std::size_t num_shared = 0;           // shared moments of the whole input
  RigAdjustment adjustment;
  std::vector<BoardRigMoment> judged;
  for (int round = 0;; ++round) {
    try {
      adjustment = AdjustBoardRig(cameras, board, options, left_out);
    } catch (const Error&) {
      if (round == 0) throw;
      // Leaving the disagreeing moments out disconnected the rig: judge the previous
      // round's moments.
      break;
    }
    judged = JudgeMoments(cameras, adjustment, options);
    if (round == 0) num_shared = judged.size();
    double worst = 0.0;
    for (const BoardRigMoment& m : judged) worst = std::max(worst, m.disagreement);
    if (worst <= 1.0) {
      BoardRigSummary summary = std::move(adjustment.summary);
      summary.moments = judged;
      for (BoardRigMoment& m : dropped) summary.moments.push_back(m);
      SortWorstFirst(&summary.moments);
      return summary;
    }
    std::vector<BoardRigMoment> worst_moments;
    for (const BoardRigMoment& m : judged) {
      if (m.disagreement > 1.0 && m.disagreement >= 0.5 * worst)
        worst_moments.push_back(m);
    }
    if (2 * (judged.size() - worst_moments.size()) <= num_shared) break;
    for (BoardRigMoment& m : worst_moments) {
      m.used = false;
      left_out.insert(m.name);
      dropped.push_back(m);
    }
  }
  // Rejected: the last adjustment's judgement of its moments, and those left out before.
  BoardRigSummary summary = std::move(adjustment.summary);
  for (BoardRigMoment& m : judged) {
    if (left_out.count(m.name)) continue;  // judged again below, when it was left out
    m.used = m.disagreement <= 1.0;
    summary.moments.push_back(m);
  }
  for (BoardRigMoment& m : dropped) summary.moments.push_back(m);
  SortWorstFirst(&summary.moments);
  summary.rejection = RejectionText(
      summary.moments, static_cast<std::size_t>(summary.NumMomentsLeftOut()), options);
  return summary;
}

}  // namespace hoikit
