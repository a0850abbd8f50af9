"""The hands-multiview simulator's world as arrays, against its truth computed
independently: the good detections lie within the noise of the projected true
keypoints, the gross ones far from them, the missing ones are NaN."""
import unittest

import numpy as np

import hoikit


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
