"""Boards and calibration from Python: the corners detect_board finds in an image
rendered here with numpy (a chessboard through a known homography) against their true
projections, and calibrate_intrinsics on corner arrays projected with numpy's OpenCV
formulas against the true camera (and against cv2.calibrateCamera when cv2 exists)."""
import unittest

import numpy as np

import hoikit
from helpers import opencv_project

try:
    import cv2
except ImportError:  # pragma: no cover
    cv2 = None

TRUE_PARAMS = np.array([900.0, 905.0, 641.0, 358.5, -0.12, 0.05, 4e-4, -3e-4, 0.0])


def board_poses(rng, count):
    """cam_from_board (R, t) for views of a 9 x 6, 30 mm board filling much of the image."""
    poses = []
    for _ in range(count):
        tilt = rng.normal(0, 0.3, 3)
        k = np.array([[0, -tilt[2], tilt[1]], [tilt[2], 0, -tilt[0]], [-tilt[1], tilt[0], 0]])
        angle = np.linalg.norm(tilt)
        k /= angle
        r = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
        centre = np.array([rng.uniform(-0.12, 0.12), rng.uniform(-0.07, 0.07), rng.uniform(0.45, 0.7)])
        t = centre - r @ np.array([0.12, 0.075, 0.0])  # the board's middle at `centre`
        poses.append((r, t))
    return poses


def render_chessboard(k, r, t, width, height, square, cols, rows, samples=4):
    """Gray image of a chessboard (inner corners cols x rows, origin at the first inner
    corner) seen by a distortion-free camera, supersampled samples^2 per pixel."""
    h = k @ np.column_stack([r[:, 0], r[:, 1], t])
    h_inv = np.linalg.inv(h)
    offsets = (np.arange(samples) + 0.5) / samples - 0.5
    image = np.zeros((height, width))
    ys, xs = np.mgrid[0:height, 0:width].astype(float)
    for dy in offsets:
        for dx in offsets:
            p = h_inv @ np.stack([(xs + dx).ravel(), (ys + dy).ravel(), np.ones(xs.size)])
            bx, by = p[0] / p[2], p[1] / p[2]
            i, j = np.floor(bx / square), np.floor(by / square)
            inside = (i >= -1) & (i <= cols - 1) & (j >= -1) & (j <= rows - 1)
            margin = (bx > -2 * square) & (bx < (cols + 1) * square) & (by > -2 * square) & (by < (rows + 1) * square)
            value = np.where(margin, 235.0, 120.0)
            value = np.where(inside & ((i + j) % 2 == 0), 20.0, value)
            image += value.reshape(height, width)
    return np.round(image / samples**2).astype(np.uint8)


class BoardDetectionTest(unittest.TestCase):
    def test_detected_corners_are_the_true_projections(self):
        board = hoikit.CalibrationBoard("chessboard:9x6:0.03")
        self.assertEqual(board.num_corners, 54)
        k = np.array([[700.0, 0, 319.5], [0, 700.0, 239.5], [0, 0, 1]])
        r, t = board_poses(np.random.default_rng(2), 1)[0]
        t = t + [0.0, 0.0, 0.05]
        image = render_chessboard(k, r, t, 640, 480, 0.03, 9, 6)
        found = hoikit.detect_board(image, board)
        self.assertIsNotNone(found)
        ids, pixels = found
        self.assertEqual(len(ids), 54)
        x = board.corners_in_board(ids) @ r.T + t
        truth = (x[:, :2] / x[:, 2:]) * [700.0, 700.0] + [319.5, 239.5]
        if np.linalg.norm(pixels[0] - truth[0]) > 5:  # a chessboard may come back rotated
            truth = truth[::-1]
        error = np.linalg.norm(pixels - truth, axis=1)
        self.assertLess(np.median(error), 0.1)
        self.assertLess(error.max(), 0.3)
        self.assertIsNone(hoikit.detect_board(np.full((480, 640), 200, np.uint8), board))

    def test_bad_images_and_options(self):
        board = hoikit.CalibrationBoard("chessboard:9x6:0.03")
        with self.assertRaisesRegex(ValueError, r"image: expected uint8 of shape \(H, W\)"):
            hoikit.detect_board(np.zeros((4, 4, 2), np.uint8), board)
        with self.assertRaises(hoikit.UsageError):
            hoikit.detect_board(np.zeros((8, 8), np.uint8), board, min_corners=-1)
        with self.assertRaises(hoikit.Error):
            hoikit.CalibrationBoard("chessboard:9x:0.03")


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
        np.testing.assert_allclose(params[4:6], TRUE_PARAMS[4:6], atol=0.02)
        if cv2 is not None:  # the same views through OpenCV's own calibration
            rms, k, dist, _, _ = cv2.calibrateCamera(
                [p.astype(np.float32) for p in self.points],
                [p.astype(np.float32) for p in self.pixels], (1280, 720), None, None)
            self.assertAlmostEqual(s.rms_px, rms, delta=0.01)
            np.testing.assert_allclose(params[:2], [k[0, 0], k[1, 1]], atol=1.0)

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
