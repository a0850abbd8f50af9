"""Intrinsic calibration from Python: calibrate_intrinsics on corner arrays projected
with numpy's OpenCV formulas (tests/helpers.py) against the true camera, and against
cv2.calibrateCamera on the same views when cv2 exists."""
import unittest

import numpy as np

import hoikit
from helpers import opencv_project
from test_boards import board_poses

try:
    import cv2
except ImportError:  # pragma: no cover
    cv2 = None

TRUE_PARAMS = np.array([900.0, 905.0, 641.0, 358.5, -0.12, 0.05, 4e-4, -3e-4, 0.0])


class CalibrationTest(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(7)
        self.board = hoikit.CalibrationBoard("chessboard:9x6:0.03")
        corners = self.board.corners_in_board()
        self.points, self.pixels = [], []
        for r, t in board_poses(rng, 16):
            px = opencv_project(corners @ r.T + t, TRUE_PARAMS)
            self.points.append(corners)
            self.pixels.append(px + rng.normal(0, 0.1, px.shape))

    def test_corner_arrays_recover_the_camera(self):
        s = hoikit.calibrate_intrinsics(self.points, self.pixels, 1280, 720)
        self.assertEqual(s.views_used, 16)
        self.assertLess(abs(s.rms_px - 0.1 * np.sqrt(2)), 0.03)  # the noise
        params = np.asarray(s.camera.params)
        np.testing.assert_allclose(params[:4], TRUE_PARAMS[:4], atol=1.5)
        # The distortion coefficients trade off (k2 against k3); the projection they
        # give is what must be right, over the image region the views covered.
        g = np.linspace(-0.3, 0.3, 13)
        rays = np.array([[x, y, 1.0] for x in g for y in g])
        np.testing.assert_allclose(s.camera.project(rays), opencv_project(rays, TRUE_PARAMS),
                                   rtol=0, atol=1.0)
        # The parameters' covariance: the estimate's error against the truth, whitened
        # by it, is chi-square with 9 degrees of freedom (99.9 % below 27.9).
        cov = np.asarray(s.params_covariance)
        self.assertEqual(cov.shape, (9, 9))
        np.testing.assert_allclose(cov, cov.T, rtol=0, atol=1e-12 * np.abs(cov).max())
        error = params - TRUE_PARAMS
        self.assertLess(error @ np.linalg.solve(cov, error), 27.9)
        if cv2 is not None:  # the same views through OpenCV's own calibration
            rms, k, dist, _, _ = cv2.calibrateCamera(
                [p.astype(np.float32) for p in self.points],
                [p.astype(np.float32) for p in self.pixels], (1280, 720), None, None)
            # Both reach the same least-squares optimum (the Huber loss is quadratic at
            # 0.1 px residuals).
            self.assertAlmostEqual(s.rms_px, rms, delta=1e-4)
            np.testing.assert_allclose(params[:4], [k[0, 0], k[1, 1], k[0, 2], k[1, 2]],
                                       rtol=0, atol=0.01)
            np.testing.assert_allclose(params[4:], dist.ravel(), rtol=0, atol=1e-4)

    def test_bad_views(self):
        with self.assertRaisesRegex(ValueError, r"pixels\[2\]: expected shape \(N, 2\)"):
            pixels = list(self.pixels)
            pixels[2] = pixels[2][:10]
            hoikit.calibrate_intrinsics(self.points, pixels, 1280, 720)
        with self.assertRaisesRegex(ValueError, r"pixels\[0\]: not finite"):
            pixels = [p.copy() for p in self.pixels]
            pixels[0][3, 1] = np.nan
            hoikit.calibrate_intrinsics(self.points, pixels, 1280, 720)
        with self.assertRaises(hoikit.BadInputError):  # fewer than min_views
            hoikit.calibrate_intrinsics(self.points[:3], self.pixels[:3], 1280, 720)
        with self.assertRaisesRegex(ValueError, "model"):
            hoikit.calibrate_intrinsics(self.points, self.pixels, 1280, 720, model="kb")


if __name__ == "__main__":
    unittest.main()
