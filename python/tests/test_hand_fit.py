"""The multi-view hand fit from Python: the stand-in model posed with known
parameters, seen by a 12-camera ring with pixel noise and triangulated with
millimetre noise; the fit recovers the true keypoints and mesh within the noise."""
import unittest

import numpy as np

import hoikit


class HandFitTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rng = np.random.default_rng(12)
        cls.model = hoikit.HandModel.stand_in("right")
        cls.rig = hoikit.ring_rig(num_cameras=12)
        frames = 6
        cls.shape = rng.normal(0, 0.5, cls.model.num_shape)
        base = rng.normal(0, 0.15, 45)
        cls.truth, cls.vertices = [], []
        for f in range(frames):
            pose = base + 0.1 * np.sin(0.4 * f + np.arange(45))
            posed = cls.model.forward([0.2, 0.1 + 0.03 * f, -0.3], pose, cls.shape,
                                      [0.002 * f, 0.0, 0.12])
            cls.truth.append(posed.keypoints)
            cls.vertices.append(posed.vertices)
        cls.truth = np.array(cls.truth)
        flat = cls.truth.reshape(-1, 3)
        cls.pixels = np.stack([c.camera.project(c.cam_from_rig.transform(flat)).reshape(frames, 21, 2)
                               for c in cls.rig.cameras], axis=1)  # (F, V, 21, 2)
        cls.pixels += rng.normal(0, 0.5, cls.pixels.shape)
        cls.keypoints3d = cls.truth + rng.normal(0, 0.001, cls.truth.shape)

    def test_fit_recovers_the_true_keypoints(self):
        fit = hoikit.fit_hand(self.model, self.rig, self.pixels, self.keypoints3d,
                              sigma_2d_px=0.5, sigma_3d_m=0.001)
        self.assertTrue(fit.fitted.all())
        self.assertEqual(fit.shape.shape, (10,))
        error = np.linalg.norm(fit.keypoints - self.truth, axis=2)
        self.assertLess(error.mean(), 0.0015)  # below the 1 mm x sqrt(3) of the 3D input
        self.assertLess(fit.reprojection_px.max(), 1.5)
        # The fitted parameters pose the model onto the true mesh.
        posed = self.model.forward(fit.global_rotation[0], fit.hand_pose[0], fit.shape,
                                   fit.translation[0])
        np.testing.assert_allclose(posed.keypoints, fit.keypoints[0], atol=1e-9)
        self.assertLess(np.linalg.norm(posed.vertices - self.vertices[0], axis=1).mean(), 0.003)

    def test_missing_keypoints_and_bad_input(self):
        keypoints3d = self.keypoints3d.copy()
        keypoints3d[0, :] = np.nan  # frame 0 not triangulated: skipped, not refused
        fit = hoikit.fit_hand(self.model, self.rig, self.pixels, keypoints3d)
        self.assertFalse(fit.fitted[0])
        self.assertEqual(fit.skipped, 1)
        self.assertTrue(np.all(fit.keypoints[0] == 0))
        with self.assertRaisesRegex(ValueError, r"pixels: expected shape \(F, V, 21, 2\)"):
            hoikit.fit_hand(self.model, self.rig, self.pixels[:, :4], self.keypoints3d)
        with self.assertRaisesRegex(ValueError, r"keypoints3d: expected shape \(F, 21, 3\)"):
            hoikit.fit_hand(self.model, self.rig, self.pixels, self.keypoints3d[:2])
        scores = np.ones(self.pixels.shape[:3])
        scores[1, 2, 3] = np.nan
        with self.assertRaisesRegex(ValueError, "scores: not finite"):
            hoikit.fit_hand(self.model, self.rig, self.pixels, self.keypoints3d, scores)
        with self.assertRaises(hoikit.UsageError) as e:
            hoikit.fit_hand(self.model, self.rig, self.pixels, self.keypoints3d, sigma_2d_px=0)
        self.assertIn("sigma_2d_px", str(e.exception))


if __name__ == "__main__":
    unittest.main()
