"""Triangulation from Python against ground truth: exact points from exact
observations, and the robust batch on a 12-camera ring with noise and gross errors."""
import unittest

import numpy as np

import hoikit
from helpers import project_rig, random_points


class TriangulationTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rig = hoikit.ring_rig()  # 12 cameras, 2048 x 1536, k1 = -0.08, k2 = 0.02
        cls.cams_from_world = np.stack([c.cam_from_rig.matrix[:3] for c in cls.rig.cameras])

    def normalised(self, points):
        out = []
        for cam in self.rig.cameras:
            x = cam.cam_from_rig.transform(points)
            out.append(x[:, :2] / x[:, 2:])
        return np.stack(out, axis=1)  # (N, V, 2)

    def test_exact_observations_give_the_point(self):
        rng = np.random.default_rng(2)
        points = random_points(rng, 50)
        obs = self.normalised(points)
        one = hoikit.triangulate_point(self.cams_from_world, obs[0])
        self.assertTrue(one.ok)
        self.assertEqual(one.status, hoikit.TriangulationStatus.success)
        np.testing.assert_allclose(one.point_in_world, points[0], atol=1e-12)
        many = hoikit.triangulate_points(self.cams_from_world, obs, method="normal_equations")
        np.testing.assert_array_equal(many["status"], 0)
        np.testing.assert_allclose(many["points_in_world"], points, atol=1e-12)

    def test_distorted_pixels_through_unproject(self):
        rng = np.random.default_rng(3)
        points = random_points(rng, 20)
        pixels = project_rig(self.rig, points)
        obs = np.stack([c.camera.unproject(pixels[:, v])[0]
                        for v, c in enumerate(self.rig.cameras)], axis=1)
        many = hoikit.triangulate_points(self.cams_from_world, obs)
        np.testing.assert_allclose(many["points_in_world"], points, atol=1e-9)

    def test_failures_are_statuses_not_nan(self):
        obs = self.normalised(random_points(np.random.default_rng(4), 3))
        observed = np.ones((3, 12), bool)
        observed[1, 1:] = False
        r = hoikit.triangulate_points(self.cams_from_world, obs, observed)
        self.assertEqual(r["status"][1], int(hoikit.TriangulationStatus.too_few_views))
        np.testing.assert_array_equal(r["points_in_world"][1], 0.0)
        with self.assertRaises(hoikit.UsageError) as caught:
            hoikit.triangulate_point(self.cams_from_world, obs[0], min_depth=-1.0)
        self.assertEqual(caught.exception.field, "min_depth")
        with self.assertRaisesRegex(TypeError, "unexpected keyword argument 'min_dept'"):
            hoikit.triangulate_point(self.cams_from_world, obs[0], min_dept=1.0)

    def test_ransac_rejects_gross_errors(self):
        rng = np.random.default_rng(5)
        points = random_points(rng, 300)
        pixels = project_rig(self.rig, points) + rng.normal(0, 0.5, (300, 12, 2))
        gross = rng.random((300, 12)) < 0.2
        pixels[gross] += rng.choice([-1, 1], (gross.sum(), 2)) * rng.uniform(60, 300, (gross.sum(), 2))
        missing = rng.random((300, 12)) < 0.1
        pixels[missing] = np.nan
        r = hoikit.triangulate_robust(self.rig, pixels, seed=3)
        self.assertTrue(r.ok.all())
        error = np.linalg.norm(r.points_in_rig - points, axis=1)
        self.assertLess(np.median(error), 0.5e-3)
        self.assertLess(error.max(), 3e-3)
        # Every gross error is flagged invalid; missing views are never valid.
        self.assertFalse((r.valid & gross).any())
        self.assertFalse((r.valid & missing).any())
        good = ~gross & ~missing
        self.assertGreater((r.valid & good).sum() / good.sum(), 0.97)
        self.assertEqual(r.summary.num_points, 300)
        self.assertEqual(r.summary.num_observations, int((~missing).sum()))
        self.assertIn("BatchTriangulationSummary(num_points=300", repr(r.summary))
        # The noise estimate per view is the simulated 0.5 px, within 25 %.
        np.testing.assert_allclose(r.summary.noise_sigma_px, 0.5, rtol=0.25)

    def test_robust_scores_and_refused_nan(self):
        rng = np.random.default_rng(6)
        points = random_points(rng, 10)
        pixels = project_rig(self.rig, points)
        scores = np.ones((10, 12))
        scores[:, :10] = 0.0  # two views left: still a point
        r = hoikit.triangulate_robust(self.rig, pixels, scores, method="subset")
        self.assertTrue(r.ok.all())
        np.testing.assert_array_equal(r.valid[:, :10], False)
        np.testing.assert_allclose(r.points_in_rig, points, atol=1e-6)
        pixels[0, 11] = np.nan
        with self.assertRaisesRegex(ValueError, r"pixels\[0, 11\]: not finite where scores > 0"):
            hoikit.triangulate_robust(self.rig, pixels, scores)
        with self.assertRaisesRegex(ValueError, r"pixels: expected shape \(P, V, 2\)"):
            hoikit.triangulate_robust(self.rig, pixels[:, :5])


if __name__ == "__main__":
    unittest.main()
