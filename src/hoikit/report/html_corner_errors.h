// The corner figures of the calibration section: every detected chessboard corner of
// a camera (its coverage of the image) and the
// detected-minus-true errors of chessboard and capture marker corners (the
// detector's own error, seed 004 Figs. 6.1-6.2's residuals measured against ground
// truth). Reads results/calib/<camera>/*.csv, results/capture/step_NNN/<camera>.csv
// and their ground_truth/ twins (io/calibration/corners_csv.h).
#pragma once

#include <string>

#include "hoikit/io/session/session.h"
#include "hoikit/report/html_session_data.h"

namespace hoikit {

// Throws the readers' Error (naming the file) on a malformed corner file. Views and
// steps without a ground-truth twin add detections but no errors.
CameraCorners ReadCameraCorners(const SessionLayout& layout, const std::string& camera);

}  // namespace hoikit
