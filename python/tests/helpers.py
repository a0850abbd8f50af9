"""Shared pieces of the Python tests: independent numpy projections (OpenCV's formulas,
written from its documentation, not from hoikit) and a synthetic multi-view scene."""
import numpy as np


def opencv_project(points_in_cam, params):
    """cv2.projectPoints with zero rvec/tvec: pinhole + radial-tangential (5 or 8
    coefficients k1, k2, p1, p2, k3[, k4, k5, k6]), as OpenCV's calib3d documents it."""
    fx, fy, cx, cy = params[:4]
    k = np.zeros(8)
    k[: len(params) - 4] = params[4:]
    k1, k2, p1, p2, k3, k4, k5, k6 = k
    x = points_in_cam[:, 0] / points_in_cam[:, 2]
    y = points_in_cam[:, 1] / points_in_cam[:, 2]
    r2 = x * x + y * y
    radial = (1 + k1 * r2 + k2 * r2**2 + k3 * r2**3) / (1 + k4 * r2 + k5 * r2**2 + k6 * r2**3)
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return np.stack([fx * xd + cx, fy * yd + cy], axis=1)


def fisheye_project(points_in_cam, params):
    """cv2.fisheye.projectPoints (Kannala-Brandt, skew 0)."""
    fx, fy, cx, cy, k1, k2, k3, k4 = params
    a = points_in_cam[:, 0] / points_in_cam[:, 2]
    b = points_in_cam[:, 1] / points_in_cam[:, 2]
    r = np.hypot(a, b)
    theta = np.arctan(r)
    t2 = theta * theta
    theta_d = theta * (1 + k1 * t2 + k2 * t2**2 + k3 * t2**3 + k4 * t2**4)
    scale = np.where(r > 1e-12, theta_d / np.maximum(r, 1e-300), 1.0)
    return np.stack([fx * a * scale + cx, fy * b * scale + cy], axis=1)


def project_rig(rig, points_in_rig):
    """Pixels (P, V, 2) of points (P, 3) in every camera of the rig, through numpy's
    OpenCV formulas (the ring rig's cameras are 'opencv' models)."""
    out = []
    for cam in rig.cameras:
        x = cam.cam_from_rig.transform(points_in_rig)
        assert np.all(x[:, 2] > 0)
        out.append(opencv_project(x, cam.camera.params))
    return np.stack(out, axis=1)


def random_points(rng, n, centre=(0.0, 0.0, 0.15), half_size=0.15):
    return np.asarray(centre) + rng.uniform(-half_size, half_size, size=(n, 3))
