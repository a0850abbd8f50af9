"""The hands-mono world (seed 000's monocular ranging session) as arrays, against the
CLI and closed forms: `hoikit simulate hands-mono` with the same seed and options
writes the same keypoints and truth (to the 17 digits of its JSON); the distance is the
norm of the palm centre, the test distances are exactly the ones asked for (the calibration's close to its
one), the palm
tilt is the angle between the palm's normal and the line of sight, and every condition
cell holds frames_per_sequence frames. The CLI is $HOIKIT_CLI (CTest sets it)."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import hoikit

CLI = os.environ.get("HOIKIT_CLI", "")
OPTIONS = dict(seed=5, subjects=2, frames_per_sequence=3, distances_cm=[30, 60],
               calibration_frames=10, fit_frames=20)
CLI_FLAGS = ["--seed", "5", "--subjects", "2", "--frames-per-distance", "3",
             "--distances-cm", "30", "60", "--calibration-frames", "10", "--fit-frames", "20"]


def read_jsonl(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


class HandsMonoWorldTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hoikit.hands_mono_world(**OPTIONS)

    def test_counts_and_conditions(self):
        test = self.world.test
        self.assertEqual(len(test.distance), 2 * 2 * 2 * 2 * 3)
        self.assertEqual(test.pixels.shape, (48, 21, 2))
        self.assertEqual(len(self.world.subjects), 2)
        self.assertEqual(self.world.subjects[0].calibration.pixels.shape, (10, 21, 2))
        self.assertEqual(self.world.fit.keypoints_in_cam.shape, (20, 21, 3))
        for cm in (30, 60):
            for outdoor in (False, True):
                for occluded in (False, True):
                    cell = (test.distance_cm == cm) & (test.outdoor == outdoor) & (
                        test.occluded == occluded)
                    self.assertEqual(cell.sum(), 2 * 3)
        self.assertTrue(all(len(k) > 0 for k, o in zip(test.occluded_keypoints, test.occluded)
                            if o))

    def test_distances_are_exact_and_the_palm_tilt_is_the_normal_angle(self):
        for frames in (self.world.test, self.world.fit, self.world.subjects[1].calibration):
            np.testing.assert_allclose(frames.distance, np.linalg.norm(frames.palm_in_cam, axis=1),
                                       rtol=0, atol=1e-15)
            k = frames.keypoints_in_cam
            normal = np.cross(k[:, 5] - k[:, 0], k[:, 17] - k[:, 0])
            cos = np.abs(np.sum(normal * frames.palm_in_cam, axis=1)) / (
                np.linalg.norm(normal, axis=1) * frames.distance)
            np.testing.assert_allclose(frames.palm_tilt, np.arccos(np.minimum(cos, 1)), atol=1e-9)
        test = self.world.test
        np.testing.assert_allclose(test.distance, test.distance_cm / 100.0, rtol=0, atol=1e-12)
        calibration = self.world.subjects[0].calibration
        # Algorithm 1's sequence drifts into the centre at the known distance.
        np.testing.assert_allclose(calibration.distance, self.world.calibration_distance,
                                   rtol=0, atol=0.015)
        np.testing.assert_allclose(calibration.distance[-5:], self.world.calibration_distance,
                                   rtol=0, atol=0.002)
        fit = self.world.fit.distance
        self.assertTrue(np.all((fit >= 0.15 - 1e-9) & (fit <= 1.10 + 1e-9)))

    def test_pixels_lie_near_the_projected_truth(self):
        test = self.world.test
        clean = ~test.occluded
        projected = self.world.camera.project(test.keypoints_in_cam[clean].reshape(-1, 3))
        error = np.linalg.norm(projected - test.pixels[clean].reshape(-1, 2), axis=1)
        sigma = test.keypoint_noise_px[clean].reshape(-1)
        self.assertLess(np.median(error), 60)  # the detector's contraction + noise
        self.assertGreater(np.median(error), 0.1)  # but not the projection itself
        self.assertTrue(np.all(sigma > 0))

    def test_options_are_checked(self):
        with self.assertRaisesRegex(hoikit.UsageError, "subjects"):
            hoikit.hands_mono_world(subjects=0)
        with self.assertRaisesRegex(hoikit.UsageError, "fit_frames"):
            hoikit.hands_mono_world(fit_frames=5)
        with self.assertRaises(TypeError):
            hoikit.hands_mono_world(no_such_option=1)
        self.assertEqual(hoikit.HandsMonoOptions().distances_cm, list(range(20, 101, 10)))
        tilted = hoikit.hands_mono_world(**OPTIONS, device_roll=0.0, indoor_sigma_px=0.7)
        self.assertEqual(tilted.device.roll, 0.0)

    @unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "HOIKIT_CLI is not the hoikit program")
    def test_same_numbers_as_simulate_hands_mono(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "session")
            done = subprocess.run([CLI, "simulate", "hands-mono", "--out", out, "-q", *CLI_FLAGS],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            sets = [("test", self.world.test), ("fit", self.world.fit)] + [
                (f"calibration_s{s.id}", s.calibration) for s in self.world.subjects]
            for name, frames in sets:
                with self.subTest(set=name):
                    keypoints = read_jsonl(os.path.join(out, "keypoints", name + ".jsonl"))
                    truth = read_jsonl(os.path.join(out, "ground_truth", name + ".jsonl"))
                    self.assertEqual(len(keypoints), len(frames.distance))
                    cli_px = np.array([[p[:2] for p in k["hands"][0]["keypoints"]]
                                       for k in keypoints])
                    cli_scores = np.array([[p[2] for p in k["hands"][0]["keypoints"]]
                                           for k in keypoints])
                    np.testing.assert_allclose(frames.pixels, cli_px, rtol=1e-14, atol=1e-12)
                    np.testing.assert_allclose(frames.scores, cli_scores, rtol=1e-14, atol=1e-15)
                    np.testing.assert_allclose(
                        frames.keypoints_in_cam,
                        np.array([t["keypoints_in_cam_m"] for t in truth]), rtol=0, atol=1e-15)
                    np.testing.assert_allclose(frames.distance,
                                               [t["distance_m"] for t in truth], atol=1e-15)
                    np.testing.assert_allclose(frames.keypoint_noise_px,
                                               [t["keypoint_noise_px"] for t in truth], atol=1e-12)
                    np.testing.assert_allclose(frames.palm_tilt,
                                               [t["palm_tilt_rad"] for t in truth], atol=1e-15)
                    self.assertEqual(list(frames.pose), [t["pose"] for t in truth])
                    self.assertEqual(list(frames.outdoor),
                                     [t["environment"] == "outdoor" for t in truth])
                    self.assertEqual(list(frames.occluded_keypoints),
                                     [t["occluded_keypoints"] for t in truth])


if __name__ == "__main__":
    unittest.main()
