"""The smooth triangulation of a moving hand from Python: a rigid 21-keypoint hand
translating at constant velocity in front of the 12-camera ring, with 1.5 px noise;
smoothing over time must beat the per-frame triangulation against the truth."""
import unittest

import numpy as np

import hoikit
from helpers import project_rig


class SmoothingTest(unittest.TestCase):
    def test_smoothing_beats_per_frame_against_truth(self):
        rng = np.random.default_rng(7)
        rig = hoikit.ring_rig()
        frames, fps = 40, 30.0
        # A hand-sized rigid set of keypoints (their mutual distances are constant, as
        # the bone term assumes), moving at 0.2 m/s.
        shape = rng.uniform(-0.05, 0.05, (21, 3))
        times = np.arange(frames) / fps
        velocity = np.array([0.2, -0.1, 0.05])
        truth = (np.array([0.0, 0.0, 0.15]) + shape)[None] + times[:, None, None] * velocity
        pixels = np.stack([project_rig(rig, truth[f]) for f in range(frames)])  # (F, 21, V, 2)
        pixels = pixels.transpose(0, 2, 1, 3) + rng.normal(0, 1.5, (frames, 12, 21, 2))
        r = hoikit.smooth_triangulate(rig, pixels, times=times)
        self.assertEqual(r.points_in_rig.shape, (frames, 21, 3))
        self.assertTrue(r.ok.all())
        np.testing.assert_array_equal(r.origin, 0)  # every point measured
        per_frame = np.linalg.norm(r.per_frame.points_in_rig - truth, axis=2).mean()
        smooth = np.linalg.norm(r.points_in_rig - truth, axis=2).mean()
        self.assertLess(per_frame, 1.5e-3)
        self.assertLess(smooth, 0.9 * per_frame)
        self.assertEqual(r.smoothing.hand_frames, frames)
        self.assertEqual(len(r.edge_length_m), 23)  # 20 bones + 3 palm edges
        self.assertIn("SmoothTriangulationSummary(hand_frames=40", repr(r.smoothing))

    def test_options_are_checked(self):
        rig = hoikit.ring_rig()
        with self.assertRaises(hoikit.UsageError) as caught:
            hoikit.smooth_triangulate(rig, np.zeros((2, 12, 21, 2)), times=[0.0, 0.1],
                                      acceleration_sigma=-1.0)
        self.assertEqual(caught.exception.field, "acceleration_sigma")
        with self.assertRaisesRegex(ValueError, r"loss: expected one of trivial, huber"):
            hoikit.smooth_triangulate(rig, np.zeros((2, 12, 21, 2)), times=[0.0, 0.1],
                                      loss="l2")


if __name__ == "__main__":
    unittest.main()
