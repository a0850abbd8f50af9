"""Type stubs of hoikit._hoikit, continued (_hoikit.pyi has the conventions): the hand
model and its files, the ranging models, the metrics of `hoikit eval` and the
interaction fields. A stub-only module: the names are _hoikit's."""
from enum import Enum
from types import SimpleNamespace
from typing import Any, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from ._hoikit import Array, ArrayLike, Camera

# hand/mesh_model.h, mesh_skinning.h
class HandModel:
    """A hand mesh model with MANO's structure; stand_in() is hoikit's licence-free
    stand-in (NOT MANO; docs/hand_model.md)."""
    @staticmethod
    def stand_in(side: str = "right", pca_components: int = 0,
                 flat_hand_mean: bool = False) -> HandModel: ...
    num_vertices: int
    num_shape: int
    hand_pose_size: int
    faces: npt.NDArray[np.int32]  # (F, 3)
    template_vertices: Array  # (V, 3) metres
    def forward(self, global_rotation: ArrayLike = ..., hand_pose: Optional[ArrayLike] = None,
                shape: Optional[ArrayLike] = None, translation: ArrayLike = ...) -> SimpleNamespace:
        """Linear blend skinning: global_rotation (3,) angle-axis radians, hand_pose
        (hand_pose_size,), shape (num_shape,), translation (3,) metres. Returns vertices
        (V, 3), keypoints (21, 3) hoikit's order, joints (16, 3) MANO's."""
    @staticmethod
    def load(path: str, pca_components: int = 0, flat_hand_mean: bool = False) -> HandModel:
        """A .hkm file (io/hands/hand_mesh_file.h; `hoikit hand-model import` makes one
        from MANO's pickle). BadInputError naming the file and the array."""
    @staticmethod
    def from_arrays(arrays: dict[str, ArrayLike], side: str = "right", mano: bool = True,
                    pca_components: int = 0, flat_hand_mean: bool = False) -> HandModel:
        """MANO's arrays by their pickle names: v_template (V, 3), faces (F, 3),
        J_regressor (16, V) dense, weights (V, 16), shapedirs (V, 3, S), posedirs
        (V, 3, 135), hands_components (C, 45), hands_mean (45,), tip_vertices (5,),
        parents (16,) optional; posedirs is held rounded to float32 (as .hkm files
        hold it). mano=True: MANO's licence applies."""
    def arrays(self) -> dict[str, Any]: """The arrays by MANO's names (from_arrays' input)."""
    def save(self, path: str) -> None: """Writes a .hkm file atomically."""

# ranging/
class PalmPoseOptions:
    robust_scale_px: float  # 3
    robust_scale_rel: float  # 0.03
    outlier_factor: float  # 3
    full_weight_score: float  # 0.6
    zero_weight_score: float  # 0.25
    max_iterations: int  # 6
    leave_one_out: bool  # False
    ambiguity_ratio: float  # 1.2
    world_prior: bool  # True
    world_sigma_floor_m: float  # 0.002 m

class ObservationOptions:
    min_keypoint_score: float  # 0.3
    fingers: bool  # True

def range_hands(camera: Camera, keypoints_px: ArrayLike, scores: Optional[ArrayLike] = None,
                side: str = "right", model: str = "hoikit", alpha: float = 0.0,
                beta: float = 0.0, min_keypoint_score: float = 0.3,
                **options: Any) -> SimpleNamespace:
    """A hand's distance per frame from its 21 keypoints in one camera (F, 21, 2):
    'hoikit' (robust palm PnP, the average hand's palm) or 'model1' (seed 000's similar
    triangles, camera angles alpha, beta radians). Keywords: PalmPoseOptions. Returns
    distance (F,) metres, palm_in_cam (F, 3), status (F,), ok (F,)."""
def range_status_names() -> list[str]: ...

# ranging/triangle_ranging.h (models 2-4), virtual_hand.h
class PalmCalibration:
    """Algorithm 1's subject palm."""
    triangle: Tuple[float, float, float]  # sigma |5-17|, mu |0-17|, eta |0-5|, metres
    distance: float  # metres
    frames: int

class PaperRanging:
    """Seed 000's fitted models: the SNN (palm px -> distance), the fusion's relative
    sigmas, and model4's subject palm."""
    snn_degree: int
    snn_cv_rmse: float  # metres
    snn_domain_px: Tuple[float, float]
    snn_rel_sigma: float
    triangle_rel_sigma: float
    camera_pose_rel_sigma: float
    confidence_exponent: float  # 4
    subject: Optional[PalmCalibration]

def fit_paper_ranging(camera: Camera, keypoints_px: ArrayLike, distances: ArrayLike,
                      scores: Optional[ArrayLike] = None, side: str = "right",
                      alpha: float = 0.0, beta: float = 0.0,
                      min_keypoint_score: float = 0.3) -> PaperRanging:
    """The SNN fitted on frames (F, 21, 2) with known distances (F,) metres; frames
    without the palm triangle are skipped (BadInputError when too few remain)."""
def calibrate_palm(camera: Camera, keypoints_px: ArrayLike, distance: float,
                   scores: Optional[ArrayLike] = None, side: str = "right") -> PalmCalibration:
    """Algorithm 1: the frontal palm at a known distance (metres, along the axis)."""
def range_paper_model(camera: Camera, keypoints_px: ArrayLike, ranging: PaperRanging,
                      model: int, scores: Optional[ArrayLike] = None, side: str = "right",
                      min_keypoint_score: float = 0.3) -> SimpleNamespace:
    """Model 1-4 per frame: distance (F,) metres, shallow (SNN), deep (geometry), status,
    ok, snn_refused. model4 needs ranging.subject (else status no_calibration)."""
def similar_triangle_distance(physical_length: float, pixel_length: float, focal: float) -> float:
    """f * L / l (metres)."""
def camera_pose_ranging(longitudinal: float, image_offset: ArrayLike, focal_xy: ArrayLike,
                        alpha: float = 0.0, beta: float = 0.0) -> dict[str, float]:
    """Seed 000 §3.2 (Eq. 9-14): longitudinal H, offsets d (down), d1 (right), distance
    sqrt(H^2 + d^2 + d1^2), metres."""

# metrics/
class PaConvention(Enum):
    freihand_reflection_allowed = 0
    proper_rotation = 1

class PaOptions:
    convention: PaConvention  # freihand_reflection_allowed
    norm_epsilon: float  # 1e-8

class PckOptions:
    min_threshold: float  # 0 m
    max_threshold: float  # 0.05 m
    steps: int  # 100

class HandEvalOptions:
    pa: PaOptions
    pck: PckOptions
    fscore_thresholds: list[float]  # [0.005, 0.015] m
    root: int  # 0
    bone_end: int  # 9
    fps: float  # 0: no acceleration errors

class PointErrorSummary:
    num_frames: int
    mean: float  # metres
    auc: float
    thresholds: list[float]
    pck: list[float]

class AccelErrorSummary:
    mean: float
    count: int
    per_frame: list[float]

class HandEvalSummary:
    num_frames: int
    num_evaluated: int
    failed_frames: list[int]
    pa_convention: PaConvention
    keypoints: PointErrorSummary
    keypoints_root_relative: PointErrorSummary
    keypoints_pa: PointErrorSummary
    keypoints_scale_translation: PointErrorSummary
    has_vertices: bool
    vertices_aligned_on_their_own: bool
    vertices: Optional[PointErrorSummary]
    vertices_pa: Optional[PointErrorSummary]
    fscore_thresholds: list[float]
    fscore: list[float]
    fscore_unaligned: list[float]
    accel_per_frame2: Optional[AccelErrorSummary]
    accel_per_s2: Optional[AccelErrorSummary]

def evaluate_hands(gt_keypoints: ArrayLike, pred_keypoints: ArrayLike,
                   gt_vertices: Optional[ArrayLike] = None,
                   pred_vertices: Optional[ArrayLike] = None, **options: Any) -> HandEvalSummary:
    """Every hand metric of `hoikit eval hand` (FreiHAND / HO-3D / DexYCB conventions):
    keypoints (F, 21, 3), vertices (F, V, 3), metres. Keywords: HandEvalOptions'
    fields, 'pa_' + PaOptions', 'pck_' + PckOptions'."""
def align_pa(gt: ArrayLike, pred: ArrayLike, convention: PaConvention = ...,
             norm_epsilon: float = 1e-8) -> Array:
    """FreiHAND's align_w_scale(gt, pred), (N, 3)."""
def align_scale_translation(gt: ArrayLike, pred: ArrayLike, root: int = 0,
                            bone_end: int = 9) -> Array:
    """HO-3D's align_sc_tr on (21, 3) keypoints."""
def add_error(r_est: ArrayLike, t_est: ArrayLike, r_gt: ArrayLike, t_gt: ArrayLike,
              points_in_model: ArrayLike) -> float: """BOP's ADD, metres."""
def adds_error(r_est: ArrayLike, t_est: ArrayLike, r_gt: ArrayLike, t_gt: ArrayLike,
               points_in_model: ArrayLike) -> float: """BOP's ADD-S (adi), metres."""
def rotation_error(r_est: ArrayLike, r_gt: ArrayLike) -> float: """BOP's re, radians."""
def model_diameter(points: ArrayLike) -> float: """BOP's model diameter, metres."""

# metrics/object_eval.h, ycb_auc.h
class ObjectEvalOptions:
    auc_max_distance: float  # 0.1 m
    below_threshold: float  # 0.02 m
    diameter_fraction: float  # 0.1

class ObjectMetrics:
    instances: int
    missing: int  # no finite estimate
    add_auc: float  # YCB-Video AUC, [0, 1]
    adds_auc: float
    add_below_2cm: float
    adds_below_2cm: float
    add_or_adds_01d: float
    mean_rotation_error: float  # radians
    mean_translation_error: float  # metres

def evaluate_objects(gt_ids: ArrayLike, gt_rotations: ArrayLike, gt_translations: ArrayLike,
                     est_ids: ArrayLike, est_rotations: ArrayLike, est_translations: ArrayLike,
                     est_scores: Optional[ArrayLike] = None,
                     models: dict[int, Any] = ..., **options: Any) -> SimpleNamespace:
    """`hoikit eval object` on a test set (BOP / YCB-Video): ids (N, 3) [scene, image,
    object], rotations (N, 3, 3), translations (N, 3) metres; models {id: points (P, 3)
    or (points, symmetric[, diameter])}. Returns instances (ids, estimated, add, adds,
    rotation_error, translation_error), all, per_object (ObjectMetrics),
    unknown_objects, failures. Keywords: ObjectEvalOptions."""
def ycb_auc(distances: ArrayLike, max_distance: float = 0.1) -> float:
    """The YCB-Video toolbox's AUC (VOCap) of ADD / ADD-S distances (metres), [0, 1]."""
def fraction_below(distances: ArrayLike, threshold: float = 0.02) -> float: ...
def translation_error(t_est: ArrayLike, t_gt: ArrayLike) -> float: """BOP's te, metres."""
def add_correct(error: float, diameter: float, fraction: float = 0.1) -> bool: ...

# metrics/interaction_fields.h
def interaction_fields(right: Optional[ArrayLike] = None, left: Optional[ArrayLike] = None,
                       tool: Optional[ArrayLike] = None, object: Optional[ArrayLike] = None,
                       clamp: float = ...) -> dict[str, Array]:
    """Seed 003 §A's fields "rt", "tr", "lo", "ol", "to", "ot" of one frame: per vertex of
    the first mesh the distance (metres) to the nearest vertex of the second, clamped."""
