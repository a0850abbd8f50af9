"""Type stubs of hoikit._hoikit, continued (_hoikit.pyi has the conventions):
calibration boards, intrinsic calibration, the hand fit and the simulators' worlds
(the box, hands-multiview) as arrays. A stub-only
module: the names are _hoikit's."""
from enum import Enum
from types import SimpleNamespace
from typing import Any, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from ._hoikit import Array, ArrayLike, Rig
from ._hoikit_measures import HandModel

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

# handfit/hand_fit.h
class HandFitOptions:
    use_2d: bool
    sigma_2d_px: float  # 2
    cauchy_2d: float  # 3 sigmas
    use_3d: bool
    sigma_3d_m: float  # 0.005
    cauchy_3d: float
    remask_sigmas: float  # 4
    use_angle_limits: bool
    angle_sigma_rad: float  # 0.02
    use_temporal: bool
    translation_step_sigma_m: float  # 0.01
    pose_acceleration_sigma: float  # 0.05
    rotation_acceleration_sigma_rad: float  # 0.05
    shape_sigma: float  # 1
    estimate_shape: bool  # True
    fixed_shape: Array
    joint: bool  # True
    max_iterations_frame: int  # 20
    max_iterations_joint: int  # 30
    min_keypoints: int  # 6
    threads: int  # 1

def fit_hand(model: HandModel, rig: Rig, pixels: ArrayLike, keypoints3d: ArrayLike,
             scores: Optional[ArrayLike] = None, valid: Optional[ArrayLike] = None,
             **options: Any) -> SimpleNamespace:
    """Seed 003 C.3's fit of one hand over consecutive frames: pixels (F, V, 21, 2) (NaN:
    not seen), keypoints3d (F, 21, 3) rig frame metres (NaN: none), scores (F, V, 21),
    valid (F, V, 21). Returns shape (10,), fitted (F,), global_rotation (F, 3),
    hand_pose (F, P), translation (F, 3), keypoints (F, 21, 3), reprojection_px,
    keypoint3d_m, frames, skipped, iterations, seconds."""

# sim/box_world.h, visible_corners.h
class BoxWorldOptions:
    seed: int  # 1
    steps: int  # 20
    dictionary: str  # DICT_4X4_250
    box_size_m: float  # 0.5
    panel_marker_side_m: float  # 0.09
    object_marker_side_m: float  # 0.035
    fingertip_side_m: float  # 0.02
    fingertip_marker_side_m: float  # 0.014
    pad_m: float  # 0.002
    thumb_shift_m: float  # 0.0005
    thumb_twist_rad: float  # 0.015

class BoxWorld:
    """Seed 004's acquisition box with exact truth (box frame, metres)."""
    rig: Rig
    box_markers: SimpleNamespace  # ids (M,), corners (M, 4, 3), parts
    object_markers: SimpleNamespace
    fingertip_markers: SimpleNamespace
    rotation_rad: list[float]
    box_from_object: Array  # (S, 4, 4)
    object_from_finger: Array  # (S, 4, 4, 4)
    def visible_corners(self, step: int, camera: int) -> SimpleNamespace:
        """ids (K,), corner (K,), pixels (K, 2), body (K,) 0 box, 1 object, 2-5 fingers."""

def box_world(**options: Any) -> BoxWorld: """Keywords: BoxWorldOptions."""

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

# sim/hands_mono.h, hands_mono_detector.h
class EulerIntrinsicZYX:
    yaw: float  # rad, about z, first
    pitch: float  # rad, about the new y
    roll: float  # rad, about the newest x, last

class DetectorModel:
    sigma_px: float  # 0.5 px
    sigma_crop_px: float  # 0.8 crop px
    crop_size: float  # 224
    crop_scale: float  # 3
    finger_factor: float  # 1.5
    bias_px: float  # 3.5 px
    bias_rel: float  # 0.03
    world_sigma: float  # 0.004 m
    min_score: float  # 0.86
    max_score: float  # 0.98

class HandsMonoOptions:
    seed: int  # 0
    subjects: int  # 4
    frames_per_sequence: int  # 20
    distances_cm: list[int]  # [20, 30, ..., 100]
    size_spread: float  # 0.15
    bone_jitter: float  # 0.03
    complex_fraction: float  # 0.3
    fit_subjects: int  # 6
    fit_frames: int  # 600
    fit_min_distance: float  # 0.15 m
    fit_max_distance: float  # 1.10 m
    calibration_frames: int  # 90
    calibration_distance: float  # 0.40 m
    fps: float  # 30
    width: int  # 1280
    height: int  # 960
    focal: float  # 800 px
    k1: float  # -0.03
    k2: float  # 0.01
    device: EulerIntrinsicZYX  # world_from_cam (0, 0.07, 0.21) rad
    camera_height: float  # 0.75 m
    indoor: DetectorModel
    outdoor: DetectorModel

def hands_mono_world(**options: Any) -> SimpleNamespace:
    """seed, camera, device, world_from_cam (3, 3), camera_height, calibration_distance,
    distances_cm, frames_per_sequence, subjects [id, side, size, calibration], test, fit;
    each frame set: frame, t, right, hand_score, pixels (F, 21, 2), scores (F, 21),
    world_landmarks (F, 21, 3), sequence, subject, distance_cm, outdoor, occluded, pose,
    complex, distance, palm_in_cam (F, 3), keypoints_in_cam (F, 21, 3), noise_px,
    occluded_keypoints, keypoint_noise_px (F, 21), world_noise_m (F, 21), palm_tilt.
    Keywords: HandsMonoOptions; device_*, indoor_*, outdoor_* the nested fields."""

# sim/surface_markers_world.h
class SurfaceMarkersWorldOptions:
    shape: str  # blob (blob | tool | box)
    markers: int  # 14
    noise: float  # 0.0005 m
    marker_radius: float  # 0.004 m
    seed: int  # 1

def object_shape_names() -> list[str]: ...
def object_shape_mesh(shape: str) -> tuple[Array, Array]:
    """vertices (V, 3) metres, faces (F, 3) int32."""

def surface_markers_world(**options: Any) -> SimpleNamespace:
    """vertices (V, 3), faces (F, 3), object_from_body (Rigid3), in_object (M, 3),
    in_body (M, 3); metres. Keywords: SurfaceMarkersWorldOptions."""

# sim/board_rig_world.h, wide_camera.h, calib_views.h
class WideCameraOptions:
    width: int  # 1920 px
    height: int  # 1080 px
    focal_over_width: float  # 0.47
    k1: float  # -0.25
    k2: float  # 0.065
    k3: float  # -0.005
    variation: float  # 0.03
    principal_offset: float  # 0.008
    tangential: float  # 4e-4

class CalibViewsOptions:
    board_margin_m: float  # 0.02 m
    views: int  # 24
    min_distance_m: float  # 0.3 m (board rig)
    max_distance_m: float  # 0.65 m (board rig)
    max_tilt_rad: float  # 0.7
    max_obliquity_rad: float  # 1.05
    edge_margin_px: float  # 4

class BoardRigWorldOptions:
    seed: int  # 1
    cameras: int  # 4 (2..8)
    moments: int  # 48
    lens: WideCameraOptions
    arc_radius_m: float  # 0.8
    arc_span_rad: float  # 0.9
    volume_half_x_m: float  # 0.22
    volume_half_y_m: float  # 0.12
    volume_half_z_m: float  # 0.15
    shared_max_tilt_rad: float  # 0.45
    board: CalibViewsOptions
    target: Optional[CalibrationBoard]  # None: the 9 x 6 x 30 mm chessboard

def board_rig_world(**options: Any) -> SimpleNamespace:
    """rig, board, ref_from_stage, valid_radius (C,), ref_from_board (N, 4, 4),
    target_camera (N,) (-1 shared), full_view (N, C), corners_in_ref (N, K, 3), pixels
    (N, C, K, 2) NaN where not visible, visible (N, C, K). Keywords:
    BoardRigWorldOptions; lens_*, board_* the nested fields."""

# sim/handover_world.h, handover_detector.h
class HandoverDetectorOptions:
    hand: DetectorModel
    hand_miss_probability: float  # 0.02
    hand_box_pad: float  # 0.12
    box_noise: float  # 0.02
    object_miss_probability: float  # 0.02
    min_visible_fraction: float  # 0.15
    keypoint_noise: float  # 0.02 (of the box diagonal)
    outlier_probability: float  # 0.1
    hidden_depth_m: float  # 0.02 m

class HandoverWorldOptions:
    seed: int  # 0
    sequences: int  # 3
    fps: float  # 30
    distractors: int  # 3
    target_classes: list[str]  # ['cup', 'bottle', 'box', 'mug', 'can']
    depth_drop_probability: float  # 0.01
    contact_margin_m: float  # 0.02 m
    detector: HandoverDetectorOptions

def handover_world(sequence: int = 0, **options: Any) -> SimpleNamespace:
    """name, target_class, camera, object_ids, object_classes, object_size_m (O, 3), and
    per frame: t, state, gate, target, hand_visible, palm_in_cam (F, 3),
    hand_object_distance_m, hand_object_gap_m, gripper_in_cam (F, 3), contact,
    depth_delivered, cam_from_object (F, O, 4, 4), object_boxes (F, O, 4), object_visible (F, O).
    Keywords: HandoverWorldOptions; detector_* the nested fields."""
