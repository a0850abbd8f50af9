"""Calibration boards from Python: the corners detect_board finds in an image rendered
here with numpy (a chessboard through a known homography) against their true
projections."""
import unittest

import numpy as np

import hoikit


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


if __name__ == "__main__":
    unittest.main()
