"""Marker PnP from Python: a camera's pose from a board of markers, against the pose
the pixels were made with, with one marker moved (it must be rejected)."""
import unittest

import numpy as np

import hoikit


def board(rows=3, cols=4, size=0.04, gap=0.02):
    """Corners (M, 4, 3) of a board of square markers in the z = 0 plane, ArUco order
    (top-left, top-right, bottom-right, bottom-left), metres."""
    h = size / 2
    square = np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]])
    centres = [[(c - (cols - 1) / 2) * (size + gap), (r - (rows - 1) / 2) * (size + gap), 0]
               for r in range(rows) for c in range(cols)]
    return np.array([square + np.array(c) for c in centres])


class MarkerPnpTest(unittest.TestCase):
    def test_pose_from_markers_with_an_outlier(self):
        rng = np.random.default_rng(8)
        cam = hoikit.Camera("opencv", 1280, 960, [900, 900, 640, 480, -0.1, 0.02, 0, 0, 0])
        angle = 0.4
        rotation = np.array([[1, 0, 0], [0, np.cos(angle), -np.sin(angle)],
                             [0, np.sin(angle), np.cos(angle)]])
        cam_from_world = hoikit.Rigid3(rotation, [0.01, -0.02, 0.45])
        corners = board()
        px = cam.project(cam_from_world.transform(corners.reshape(-1, 3))).reshape(-1, 4, 2)
        px += rng.normal(0, 0.2, px.shape)
        px[5] += 25.0  # a misdetected marker
        r = hoikit.estimate_pose_from_markers(cam, corners, px, ids=list(range(100, 112)))
        self.assertTrue(r.ok)
        self.assertEqual(r.num_inliers, 11)
        self.assertFalse(r.inlier[5])
        np.testing.assert_allclose(r.cam_from_world.translation, cam_from_world.translation,
                                   atol=1e-3)
        np.testing.assert_allclose(r.cam_from_world.rotation_matrix, rotation, atol=2e-3)
        self.assertLess(r.rms_px, 0.5)
        self.assertIn("MarkerPnpResult(ok=True", repr(r))

    def test_shapes_are_checked(self):
        cam = hoikit.Camera.pinhole(640, 480, 500, 500, 320, 240)
        with self.assertRaisesRegex(ValueError, r"corners_px: expected shape \(M, 4, 2\)"):
            hoikit.estimate_pose_from_markers(cam, board(), np.zeros((3, 4, 2)))
        with self.assertRaises(hoikit.UsageError) as caught:
            hoikit.estimate_pose_from_markers(cam, board(), np.zeros((12, 4, 2)),
                                              inlier_threshold_px=-1)
        self.assertEqual(caught.exception.field, "inlier_threshold_px")


if __name__ == "__main__":
    unittest.main()
