"""Type stubs of hoikit._hoikit (the C++ bindings in python/*.cc). Docstrings are the
C++ headers' comments; units are SI (metres, radians, seconds), pixels follow OpenCV
(x right, y down, (0, 0) the centre of the top-left pixel). Array shapes are given in
the docstrings: (N, 3) means N rows of x, y, z."""
from enum import Enum
from types import SimpleNamespace
from typing import Any, Optional, Sequence, Tuple, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]

def set_num_threads(num_threads: int) -> None:
    """Threads of hoikit's parallel loops (the batch triangulation); 0 = all cores."""

def _raise_test_error(kind: int, file: str, line: int, field: str) -> None: ...

# geometry/rigid3.h
class Rigid3:
    """A rigid transform target_from_source: x_in_target = R @ x_in_source + t
    (metres). Compositions read left to right: cam_from_object = cam_from_box *
    box_from_object."""
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, rotation: ArrayLike, translation: ArrayLike) -> None: ...
    @staticmethod
    def from_matrix(matrix: ArrayLike) -> Rigid3:
        """From a 4x4 [R t; 0 1] or 3x4 [R | t] matrix; R orthonormal to 1e-6."""
    @property
    def matrix(self) -> Array: """4x4 [R t; 0 1]."""
    @property
    def rotation_matrix(self) -> Array: ...
    @property
    def translation(self) -> Array: """metres"""
    @property
    def quaternion_wxyz(self) -> Array: ...
    def inverse(self) -> Rigid3: ...
    def __mul__(self, other: Rigid3) -> Rigid3: ...
    def transform(self, points: ArrayLike) -> Array:
        """x_in_target (N, 3) of points x_in_source (N, 3), metres."""

# camera/camera.h, camera_models.h
def num_params(model: str) -> int:
    """4 (fx, fy, cx, cy) + the model's distortion coefficients: opencv 9,
    opencv_rational 12, fisheye 8."""

class Camera:
    """One camera's intrinsics: model ('opencv': k1, k2, p1, p2, k3 as
    cv2.projectPoints; 'opencv_rational': + k4, k5, k6; 'fisheye': Kannala-Brandt
    k1..k4 as cv2.fisheye), image size (pixels), params fx, fy, cx, cy (pixels) then the
    distortion coefficients in OpenCV's order."""
    def __init__(self, model: str, width: int, height: int, params: Sequence[float]) -> None:
        """Raises BadInputError for a wrong parameter count, image size or focal length."""
    @staticmethod
    def pinhole(width: int, height: int, fx: float, fy: float, cx: float, cy: float,
                model: str = "opencv") -> Camera:
        """A camera with zero distortion for `model`."""
    model: str
    width: int
    height: int
    @property
    def params(self) -> Array: ...
    @property
    def K(self) -> Array: """The 3x3 camera matrix."""
    @property
    def distortion(self) -> Array: """OpenCV's order (what cv2.projectPoints takes)."""
    def project(self, points_in_cam: ArrayLike) -> Array:
        """Pixels (N, 2) of points (N, 3) in the camera frame; every point finite with
        z > 0 (ValueError naming the row otherwise)."""
    @overload
    def project_jacobian(self, points_in_cam: ArrayLike) -> Tuple[Array, Array]: ...
    @overload
    def project_jacobian(self, points_in_cam: ArrayLike, params: bool) -> Tuple[Array, Array, Array]:
        """Pixels (N, 2), d pixel / d point (N, 2, 3) pixels per metre and, with
        params=True, d pixel / d params (N, 2, P); exact (automatic differentiation)."""
    def unproject(self, pixels: ArrayLike) -> Tuple[Array, npt.NDArray[np.bool_]]:
        """Undistorted normalised coordinates (X/Z, Y/Z) (N, 2) and a validity mask (N,)
        (False, row zero, outside the model's monotonic region); to 1e-9 px."""
    def is_inside(self, pixels: ArrayLike, margin: float = 0.0) -> npt.NDArray[np.bool_]: ...
    def check(self) -> None: ...

# camera/rig.h, camera_rigs.h, io/calibration/
class RigCamera:
    def __init__(self, name: str, camera: Camera, cam_from_rig: Rigid3 = ...) -> None: ...
    name: str
    camera: Camera
    cam_from_rig: Rigid3

class Rig:
    """Named cameras, each with intrinsics and cam_from_rig (the rig frame is the box
    frame of an acquisition box, the reference camera of a board rig)."""
    def __init__(self, cameras: Sequence[RigCamera] = ...) -> None: ...
    cameras: list[RigCamera]
    @property
    def names(self) -> list[str]: ...
    def find(self, name: str) -> Optional[RigCamera]: ...
    def __len__(self) -> int: ...

def ring_rig(num_cameras: int = 12, radius_m: float = 1.1, low_height_m: float = 0.55,
             high_height_m: float = 0.95, target: ArrayLike = (0.0, 0.0, 0.15),
             width: int = 2048, height: int = 1536, focal_px: float = 1800.0,
             k1: float = -0.08, k2: float = 0.02) -> Rig:
    """The multi-view simulators' ring of cameras around a table, all looking at
    `target` (metres); names cam00, cam01, ..."""
def box_rig() -> Rig: """The acquisition box's four cameras (seed 004)."""
def read_intrinsics_yaml(path: str) -> Camera:
    """OpenCV FileStorage YAML (camera_matrix, distortion_coefficients); errors name the
    file and key (BadInputError; IoError when unreadable)."""
def write_intrinsics_yaml(path: str, camera: Camera) -> None:
    """Atomic; 17 significant digits (reading gives back the same bits)."""
def read_rig_yaml(path: str) -> Tuple[Rig, str]:
    """(rig, frame): frame 'box' or 'ref'. Errors name the file and key
    ('cameras.left.cam_from_box')."""
def write_rig_yaml(path: str, rig: Rig, frame: str = "box") -> None: ...

# geometry/triangulation.h
class TriangulationStatus(Enum):
    success = 0
    too_few_views = 1
    invalid_input = 2
    degenerate = 3
    small_ray_angle = 4
    behind_camera = 5

class LinearTriangulationMethod(Enum):
    conditioned_dlt = 0
    normal_equations = 1

class TriangulationOptions:
    method: LinearTriangulationMethod  # conditioned_dlt
    min_depth: float  # 0.0 m
    min_ray_angle: float  # 0.0 rad
    reweighting_iterations: int  # 3

class TriangulationResult:
    status: TriangulationStatus
    point_in_world: Array  # metres; zero unless ok
    max_ray_angle: float  # radians
    rms_reprojection_error: float  # normalised units
    ok: bool

def triangulate_point(cams_from_world: ArrayLike, points_normalised: ArrayLike, *,
                      method: str | LinearTriangulationMethod = "conditioned_dlt",
                      min_depth: float = 0.0, min_ray_angle: float = 0.0,
                      reweighting_iterations: int = 3) -> TriangulationResult:
    """One point from V >= 2 views: cams_from_world (V, 3, 4) [R | t], undistorted
    normalised coordinates (V, 2). Hartley & Zisserman §12.2 (conditioned DLT with
    Hartley-Sturm reweighting) or the normal equations."""
def triangulate_points(cams_from_world: ArrayLike, points_normalised: ArrayLike,
                       observed: Optional[ArrayLike] = None, **options: Any) -> dict[str, Array]:
    """N points at once: points_normalised (N, V, 2), observed (N, V) booleans. Returns
    points_in_world (N, 3), status (N,) int8, max_ray_angle (N,), rms_reprojection_error
    (N,). Options as triangulate_point."""

# multiview/robust_point.h, batch_triangulation.h
class RobustMethod(Enum):
    ransac = 0
    subset = 1

class PointStatus(Enum):
    ok = 0
    too_few_views = 1
    no_consensus = 2

class PointRefinementOptions:
    max_iterations: int  # 10
    weight_by_score: bool  # True
    min_depth: float  # 1e-3 m

class RobustTriangulationOptions:
    method: RobustMethod  # ransac
    inlier_radius_px: float  # 30 (seed 003 Eq. 3)
    exhaustive_pairs: int  # 28
    max_hypotheses: int  # 64
    confidence: float  # 0.999
    min_ray_angle: float  # 0.02 rad
    min_depth: float  # 1e-3 m
    refine: bool  # True
    refinement: PointRefinementOptions
    max_rounds: int  # 4
    subset_max_error_px: float  # 10
    max_subsets: int  # 5000

class AdaptiveRadiusOptions:
    enabled: bool  # True
    sigmas: float  # 4
    min_radius_px: float  # 4
    min_samples: int  # 30

class BatchTriangulationOptions:
    point: RobustTriangulationOptions
    adaptive: AdaptiveRadiusOptions
    seed: int  # 0
    def check(self) -> None: ...

class BatchTriangulationSummary:
    num_points: int
    num_ok: int
    num_too_few_views: int
    num_no_consensus: int
    num_observations: int
    num_valid_observations: int
    num_hypotheses: int
    noise_sigma_px: list[float]  # per view
    radius_px: list[float]  # per view
    seconds: float

def triangulate_robust(rig: Rig, pixels: ArrayLike, scores: Optional[ArrayLike] = None,
                       **options: Any) -> SimpleNamespace:
    """RANSAC (or best subset) triangulation of P points seen by the rig's V cameras,
    refined, with the noise-adaptive second pass; parallel, GIL released. pixels
    (P, V, 2) as detected (NaN = not seen), scores (P, V) (<= 0 = not seen). Keywords:
    RobustTriangulationOptions' fields, 'refinement_' + PointRefinementOptions',
    'adaptive_' + AdaptiveRadiusOptions', seed. Returns points_in_rig (P, 3), ok (P,),
    status (P,), valid (P, V), num_valid (P,), reprojection_error_px (P,),
    num_hypotheses (P,), summary, undistortion_failures."""

# multiview/smooth_triangulation.h
class SmoothLoss(Enum):
    trivial = 0
    huber = 1
    cauchy = 2
    anipose = 3

class SmoothLinearSolver(Enum):
    conjugate_gradients = 0
    sparse_cholesky = 1

class HandTrackOptions:
    max_gap_s: float  # 0.25 s
    frame_interval_s: float  # 1/30 s

class SmoothTriangulationOptions:
    sigma_px: float  # 0: each view's estimate
    default_sigma_px: float  # 2
    loss: SmoothLoss  # cauchy
    loss_scale: float  # 3 sigmas
    all_views: bool  # False
    weight_by_score: bool  # False
    temporal_order: int  # 2 (acceleration)
    acceleration_sigma: float  # 2 m/s^2
    velocity_sigma: float  # 0.05 m/s
    bone_lengths: bool  # True
    palm_edges: bool  # True
    bone_sigma_m: float  # 0.002 m
    tracks: HandTrackOptions
    max_gap_frames: int  # 5
    reclassify_rounds: int  # 1
    reclassify_sigmas: float  # 4
    min_radius_px: float  # 4
    max_iterations: int  # 50
    function_tolerance: float  # 1e-6
    linear_solver: SmoothLinearSolver  # conjugate_gradients

class SmoothTriangulationSummary:
    hand_frames: int
    segments: int
    measured_points: int
    filled_points: int
    missing_points: int
    skipped_frames: int
    valid_before: int
    valid_after: int
    iterations: int
    initial_cost: float
    final_cost: float
    row_times: bool
    seconds: float

def smooth_triangulate(rig: Rig, pixels: ArrayLike, scores: Optional[ArrayLike] = None, *,
                       times: ArrayLike,
                       triangulation: Optional[BatchTriangulationOptions] = None,
                       **options: Any) -> SimpleNamespace:
    """One hand's 21 keypoints over F frames: per-frame robust triangulation, then the
    joint refinement over time (robust 2D term, acceleration prior, constant bone
    lengths). pixels (F, V, 21, 2), scores (F, V, 21), times (F,) seconds. Keywords:
    SmoothTriangulationOptions' fields ('tracks_' + HandTrackOptions'). Returns
    triangulate_robust's arrays shaped (F, 21, ...), origin (F, 21) (0 measured,
    1 filled, 2 missing), per_frame, edge_length_m, smoothing (the summary)."""

# markers/marker_pnp.h
class MarkerPnpOptions:
    inlier_threshold_px: float  # 3
    max_hypotheses: int  # 200

class MarkerPnpResult:
    ok: bool
    cam_from_world: Rigid3
    inlier: list[bool]
    num_inliers: int
    rms_px: float

def estimate_pose_from_markers(camera: Camera, corners_in_world: ArrayLike,
                               corners_px: ArrayLike, ids: Optional[Sequence[int]] = None, *,
                               inlier_threshold_px: float = 3.0,
                               max_hypotheses: int = 200) -> MarkerPnpResult:
    """cam_from_world from square markers: corners (M, 4, 3) metres, pixels (M, 4, 2),
    ArUco corner order. One IPPE hypothesis per marker scored on all (MSAC), the best
    refined on its inliers."""

# sync/synchronise.h
class SyncOptions:
    tolerance: float  # 0.017 s
    reference: int  # 0
    mode_halfwidth: float  # 0: a quarter of the tolerance
    estimate_offsets: bool  # True

class StreamSync:
    camera: str
    out_of_order: int
    offset: float  # seconds, t_camera = t_reference + offset
    offset_from_event: bool
    num_frames: int
    matched: int
    dropped: int
    missing: int
    max_mismatch: float
    mean_mismatch: float

class SyncResult:
    streams: list[StreamSync]
    row_time: Array  # (R,) seconds
    row_frames: npt.NDArray[np.int64]  # (R, S), -1 where missing
    reference: int
    frame_period: float
    period_ambiguous: bool

def synchronise(times: Sequence[ArrayLike], frames: Optional[Sequence[Sequence[int]]] = None,
                cameras: Optional[Sequence[str]] = None,
                event_times: Optional[Sequence[Optional[float]]] = None, *,
                tolerance: float = 0.017, reference: int = 0, mode_halfwidth: float = 0.0,
                estimate_offsets: bool = True) -> SyncResult:
    """Matches frames of several cameras by timestamps (seed 003 B.2), estimating each
    camera's constant clock offset."""

# tracking/body_pose.h
class BodyView:
    """One camera's view of a rigid body: intrinsics, the fixed cam_from_ref, the
    body's markers: corners in the BODY frame (M, 4, 3) metres, pixels (M, 4, 2), ids,
    the detector's corner sigmas (M, 4) pixels (0 = unknown)."""
    def __init__(self, camera: str, intrinsics: Camera, cam_from_ref: Rigid3,
                 corners_in_body: ArrayLike, corners_px: ArrayLike,
                 ids: Optional[Sequence[int]] = None,
                 corner_sigma_px: Optional[ArrayLike] = None) -> None: ...
    camera: str
    num_markers: int

class BodyPoseOptions:
    pnp: MarkerPnpOptions
    corner_sigma_floor_px: float  # 0.1
    default_corner_sigma_px: float  # 0.3
    huber_sigmas: float  # 3
    outlier_sigmas: float  # 6
    outlier_px: float  # 2
    max_obliquity_deg: float  # 75
    refine_rounds: int  # 3
    max_iterations: int  # 50
    per_camera_candidates: bool  # True

class BodyPoseResult:
    ok: bool
    failure: str
    ref_from_body: Rigid3
    num_cameras: int
    num_markers: int
    num_outliers: int
    rms_px: float
    mean_px: float
    inlier: list[list[bool]]
    iterations: int
    covariance: Array  # 6x6 of (w radians, dt metres)
    variance_factor: float
    rot_sigma_deg: float
    trans_sigma_mm: float

def estimate_body_pose(views: Sequence[BodyView], guesses: Sequence[Rigid3] = ...,
                       **options: Any) -> BodyPoseResult:
    """ref_from_body from markers seen by several cameras (seed 004 §5.2.2): every
    camera's marker PnP as candidates, scored on all markers, the winner refined over
    every camera's inliers (whitened, Huber), with its covariance. Keywords:
    BodyPoseOptions' fields ('pnp_' + MarkerPnpOptions')."""

# The hand model, ranging, metrics and fields; boards, calibration, the hand fit and the
# simulators: in stub-only modules.
from ._hoikit_measures import *  # noqa: F401,F403
from ._hoikit_worlds import *  # noqa: F401,F403
