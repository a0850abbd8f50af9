"""Type stubs of hoikit._hoikit, continued (_hoikit.pyi has the conventions):
calibration boards, intrinsic calibration and the hands-multiview simulator's world
as arrays. A stub-only
module: the names are _hoikit's."""
from enum import Enum
from types import SimpleNamespace
from typing import Any, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from ._hoikit import Array, ArrayLike, Rig

# markers/calibration_board.h, detect/board_detection.h
class CalibrationBoard:
    """chessboard:COLSxROWS:SQUARE_M, charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy],
    aprilgrid:COLSxROWS:TAG_M:SPACING; corners at known points of the board frame."""
    def __init__(self, spec: str) -> None: ...
    num_corners: int
    description: str
    order_ambiguous: bool
    def corners_in_board(self, ids: Optional[Sequence[int]] = None) -> Array:
        """(N, 3) metres, z = 0 (all corners: ids=None)."""

class BoardDetectionOptions:
    min_corners: int  # 8
    window_fraction: float  # 0.75
    min_half_window: int  # 2 px
    max_half_window: int  # 12 px
    max_shift_fraction: float  # 0.9

def detect_board(image: npt.ArrayLike, board: CalibrationBoard,
                 **options: Any) -> Optional[Tuple[npt.NDArray[np.int32], Array]]:
    """(ids (N,), pixels (N, 2)) of the board's corners in a uint8 (H, W) or (H, W, 3)
    BGR image, subpixel, or None. Keywords: BoardDetectionOptions."""

# calib/intrinsics.h
class IntrinsicsOptions:
    min_views: int  # 5
    huber_px: float  # 1
    outlier_view_factor: float  # 3
    outlier_view_min_rms_px: float  # 0.5
    max_rejection_rounds: int  # 3
    max_iterations: int  # 200
    num_threads: int  # 1

def calibrate_intrinsics(points_in_board: Sequence[ArrayLike], pixels: Sequence[ArrayLike],
                         width: int, height: int, model: str = "opencv",
                         names: Optional[Sequence[str]] = None,
                         **options: Any) -> SimpleNamespace:
    """A camera from views of a planar target: per view (N, 3) board points (metres) and
    (N, 2) pixels. Returns camera, rms_px, mean_px, max_px, init_rms_px, views (name,
    used, reject_reason, rms_px, cam_from_board), views_used, views_rejected, coverage
    fractions, corner_sigma_px, warnings, converged, report."""

# sim/hands_multiview_world.h
class RigKind(Enum):
    ring = 0
    box = 1

class HandsMultiviewOptions:
    seed: int  # 1
    rig: RigKind  # ring
    num_cameras: int  # 12 (ring)
    ring_radius: float  # 1.1 m
    num_frames: int  # 300
    fps: float  # 30
    wrist_speed: float  # 0.15 m/s
    noise_px: float  # 2
    missing_fraction: float  # 0.03
    gross_fraction: float  # 0.2
    gross_min_px: float  # 10
    max_offset_s: float  # 0.08
    jitter_s: float  # 0.001
    drop_fraction: float  # 0.01
    max_late_start: int  # 5
    mesh_hands: bool  # True
    held_object_radius: float  # 0 m

def hands_multiview_world(**options: Any) -> SimpleNamespace:
    """rig, true_time (T,), truth (T, 2, 21, 3) (0 left, 1 right), event_times, cameras:
    per camera name, frames (F,), t (F,), offset_s, first_true_frame, pixels
    (F, 2, 21, 2) NaN where not detected, scores (F, 2, 21), hand_scores (F, 2), labels
    (F, 2, 21) bytes '.', '-', 'd', 'f', 'h'."""
