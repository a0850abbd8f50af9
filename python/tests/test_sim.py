"""The simulators' worlds as arrays, against their own truth computed independently:
the box world's visible marker corners are the projections of its markers (and marker
PnP recovers the cameras and the object from them); the hands-multiview capture's
good detections lie within the noise of the projected true keypoints, its gross ones
far from them."""
import unittest

import numpy as np

import hoikit


class BoxWorldTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hoikit.box_world(steps=4, seed=3)

    def full_markers(self, seen, body, markers):
        """The markers of `body` with all four corners seen: (M, 4, 3), (M, 4, 2)."""
        corners_3d, corners_px = [], []
        for index, marker_id in enumerate(markers.ids):
            rows = np.nonzero((seen.body == body) & (seen.ids == marker_id))[0]
            if len(rows) == 4:
                corners_px.append(seen.pixels[rows[np.argsort(seen.corner[rows])]])
                corners_3d.append(markers.corners[index])
        return np.array(corners_3d), np.array(corners_px)

    def test_arrays_have_their_shapes(self):
        w = self.world
        self.assertEqual(len(w.rig.cameras), 4)
        self.assertEqual(w.box_markers.corners.shape, (80, 4, 3))
        self.assertEqual(w.box_from_object.shape, (4, 4, 4))
        self.assertEqual(w.object_from_finger.shape, (4, 4, 4, 4))
        np.testing.assert_allclose(np.diff(w.rotation_rad), np.pi / 2, atol=1e-12)
        with self.assertRaisesRegex(ValueError, "step"):
            w.visible_corners(4, 0)

    def test_visible_corners_are_projections_and_pnp_recovers_the_poses(self):
        w = self.world
        for c, rig_camera in enumerate(w.rig.cameras):
            with self.subTest(camera=rig_camera.name):
                seen = w.visible_corners(1, c)
                self.assertGreater(len(seen.ids), 40)
                box_3d, box_px = self.full_markers(seen, 0, w.box_markers)
                x = rig_camera.cam_from_rig.transform(box_3d.reshape(-1, 3))
                np.testing.assert_allclose(rig_camera.camera.project(x), box_px.reshape(-1, 2),
                                           rtol=0, atol=1e-9)
                pose = hoikit.estimate_pose_from_markers(rig_camera.camera, box_3d, box_px)
                self.assertTrue(pose.ok)
                np.testing.assert_allclose(pose.cam_from_world.matrix,
                                           rig_camera.cam_from_rig.matrix, atol=1e-6)
                obj_3d, obj_px = self.full_markers(seen, 1, w.object_markers)
                if len(obj_3d) >= 2:
                    pose = hoikit.estimate_pose_from_markers(rig_camera.camera, obj_3d, obj_px)
                    want = rig_camera.cam_from_rig.matrix @ w.box_from_object[1]
                    np.testing.assert_allclose(pose.cam_from_world.matrix, want, atol=1e-6)


class HandsMultiviewWorldTest(unittest.TestCase):
    def test_detections_lie_around_the_projected_truth(self):
        w = hoikit.hands_multiview_world(num_frames=24, num_cameras=6, seed=2, noise_px=2.0)
        self.assertEqual(len(w.cameras), 6)
        self.assertEqual(w.truth.shape, (24, 2, 21, 3))
        good, gross = [], []
        for cam, capture in zip(w.rig.cameras, w.cameras):
            self.assertEqual(capture.name, cam.name)
            for i, frame in enumerate(capture.frames):
                true_frame = frame + capture.first_true_frame
                for side in range(2):
                    x = cam.cam_from_rig.transform(w.truth[true_frame, side])
                    if np.any(x[:, 2] <= 0):
                        continue
                    error = np.linalg.norm(capture.pixels[i, side] - cam.camera.project(x), axis=1)
                    labels = capture.labels[i, side]
                    good += list(error[labels == ord(".")])
                    gross += list(error[labels == ord("d")])
                    self.assertTrue(np.isnan(capture.pixels[i, side][labels == ord("-")]).all())
        good = np.array(good)
        self.assertGreater(len(good), 1000)
        # 2 px per axis: the distance is Rayleigh, median 2 * sqrt(2 ln 2) = 2.35 px.
        self.assertAlmostEqual(np.median(good), 2.35, delta=0.25)
        self.assertLess(good.max(), 10.0)
        self.assertGreater(len(gross), 10)
        self.assertGreater(np.min(gross), 10.0)  # gross_min_px

    def test_bad_options_are_usage_errors(self):
        with self.assertRaises(hoikit.UsageError) as e:
            hoikit.hands_multiview_world(num_frames=0)
        self.assertEqual(e.exception.field, "num_frames")
        with self.assertRaises(TypeError):
            hoikit.hands_multiview_world(frames=3)


if __name__ == "__main__":
    unittest.main()
