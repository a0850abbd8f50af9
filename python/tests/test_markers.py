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

    def test_body_pose_from_the_box_cameras(self):
        """A body carrying a 2 x 2 marker cube face seen by the box's four cameras: the
        joint solve recovers box_from_body."""
        rng = np.random.default_rng(12)
        rig = hoikit.box_rig()
        angle = 0.5
        rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0],
                             [0, 0, 1]])
        box_from_body = hoikit.Rigid3(rotation, [0.01, 0.02, -0.015])
        # Markers on three faces of a 6 cm cube, so every camera sees some.
        face = board(rows=2, cols=2, size=0.02, gap=0.01)
        faces = [face + [0, 0, 0.03], face @ np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]]).T + [0, -0.03, 0],
                 face @ np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0]]).T + [-0.03, 0, 0],
                 face @ np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]]).T + [0.03, 0, 0]]
        corners = np.concatenate(faces)
        views = []
        for cam in rig.cameras:
            cam_from_body = cam.cam_from_rig * box_from_body
            in_cam = cam_from_body.transform(corners.reshape(-1, 3)).reshape(-1, 4, 3)
            normals = np.cross(in_cam[:, 1] - in_cam[:, 0], in_cam[:, 3] - in_cam[:, 0])
            facing = np.einsum("ij,ij->i", normals, in_cam.mean(1)) > 0
            seen = np.flatnonzero(facing & (in_cam[:, :, 2] > 0).all(1))
            px = cam.camera.project(in_cam[seen].reshape(-1, 3)).reshape(-1, 4, 2)
            px += rng.normal(0, 0.2, px.shape)
            views.append(hoikit.BodyView(cam.name, cam.camera, cam.cam_from_rig,
                                         corners[seen], px, ids=seen.tolist()))
        r = hoikit.estimate_body_pose(views)
        self.assertTrue(r.ok, r.failure)
        self.assertGreaterEqual(r.num_cameras, 2)
        np.testing.assert_allclose(r.ref_from_body.translation, box_from_body.translation, atol=5e-4)
        np.testing.assert_allclose(r.ref_from_body.rotation_matrix, rotation, atol=5e-3)
        self.assertGreater(r.trans_sigma_mm, 0.0)
        self.assertIn("BodyPoseResult(ok=True", repr(r))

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
