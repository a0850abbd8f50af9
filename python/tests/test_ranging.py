"""The ranging models from Python on a synthetic frontal hand (the stand-in hand model's
rest keypoints, i.e. the average hand) at known distances, and the closed forms of
seed 000's similar triangles and camera-pose ranging."""
import unittest

import numpy as np

import hoikit

PALM = [0, 5, 9, 13, 17]


class RangingTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.camera = hoikit.Camera.pinhole(1280, 720, 900.0, 900.0, 640.0, 360.0)
        cls.keypoints = hoikit.HandModel.stand_in("right", flat_hand_mean=True).forward().keypoints

    def frames(self, distances, offset=(0.03, -0.02)):
        """Keypoints of a palm facing the camera (hand +z towards it, fingers up), its
        palm centroid at (offset, d); pixels (F, 21, 2) and the centroids."""
        turn = np.diag([1.0, -1.0, -1.0])
        centroid = self.keypoints[PALM].mean(0)
        pixels, centres = [], []
        for d in distances:
            centre = np.array([*offset, d])
            in_cam = (self.keypoints - centroid) @ turn.T + centre
            pixels.append(self.camera.project(in_cam))
            centres.append(centre)
        return np.array(pixels), np.array(centres)

    def test_palm_pnp_recovers_the_palm(self):
        distances = np.array([0.25, 0.4, 0.6, 0.9])
        pixels, centres = self.frames(distances)
        r = hoikit.range_hands(self.camera, pixels)
        self.assertTrue(r.ok.all())
        np.testing.assert_allclose(r.distance, np.linalg.norm(centres, axis=1), rtol=0.01)
        np.testing.assert_allclose(r.palm_in_cam, centres, atol=0.01 * distances.max())

    def test_similar_triangles_model1(self):
        distances = np.array([0.3, 0.5, 0.8])
        pixels, centres = self.frames(distances)
        r = hoikit.range_hands(self.camera, pixels, model="model1")
        self.assertTrue(r.ok.all())
        np.testing.assert_allclose(r.distance, np.linalg.norm(centres, axis=1), rtol=0.03)

    def test_unusable_palm_is_a_status(self):
        pixels, _ = self.frames([0.4])
        scores = np.ones((1, 21))
        scores[0, PALM[1:]] = 0.0
        r = hoikit.range_hands(self.camera, pixels, scores)
        self.assertFalse(r.ok[0])
        self.assertEqual(r.distance[0], 0.0)
        self.assertEqual(hoikit.range_status_names()[r.status[0]], "too_few_keypoints")

    def test_closed_forms(self):
        self.assertEqual(hoikit.similar_triangle_distance(0.08, 160.0, 900.0), 900.0 * 0.08 / 160.0)
        r = hoikit.camera_pose_ranging(0.5, [90.0, -45.0], [900.0, 900.0])
        d, d1 = 0.5 * -45.0 / 900.0, 0.5 * 90.0 / 900.0
        self.assertAlmostEqual(r["d"], d, delta=1e-12)
        self.assertAlmostEqual(r["d1"], d1, delta=1e-12)
        self.assertAlmostEqual(r["distance"], np.sqrt(0.25 + d * d + d1 * d1), delta=1e-12)


if __name__ == "__main__":
    unittest.main()
