"""The handover world's ground truth as arrays, against closed forms and the CLI: the
hand-object distance is the palm's distance to the nearest object centre, the gate
follows from hand visibility and the gap to the target's box, the target is 0 exactly
while the gate is hand_object, a visible palm projects into the image; and `hoikit
simulate handover` with the same seed and rate writes the same truth (ground_truth/seqNNN.jsonl).
The CLI is $HOIKIT_CLI (CTest sets it)."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import hoikit

CLI = os.environ.get("HOIKIT_CLI", "")


class HandoverWorldTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hoikit.handover_world(0, seed=3, sequences=1, fps=10)

    def test_truth_follows_its_definitions(self):
        w = self.world
        f, o = len(w.t), len(w.object_classes)
        self.assertEqual(w.cam_from_object.shape, (f, o, 4, 4))
        self.assertEqual(w.target_class, "cup")
        self.assertEqual(w.object_classes[0], "cup")
        np.testing.assert_allclose(w.t, np.arange(f) / 10.0, rtol=0, atol=1e-12)
        centres = w.cam_from_object[:, :, :3, 3]
        nearest = np.min(np.linalg.norm(centres - w.palm_in_cam[:, None, :], axis=2), axis=1)
        np.testing.assert_allclose(w.hand_object_distance_m, nearest, rtol=0, atol=1e-15)
        at_object = w.hand_visible & (w.hand_object_gap_m <= 0.02)
        expected = np.where(at_object, "hand_object",
                            np.where(w.hand_visible, "hand_only", "no_hand"))
        self.assertEqual(list(w.gate), list(expected))
        np.testing.assert_array_equal(w.target, np.where(at_object, 0, -1))
        self.assertGreater(at_object.sum(), 3)  # the hand does reach the target
        palm_px = w.camera.project(w.palm_in_cam[w.hand_visible])
        self.assertTrue(np.all((palm_px >= -0.5) & (palm_px <= [w.camera.width - 0.5,
                                                                 w.camera.height - 0.5])))
        self.assertTrue({"idle", "approach", "grasp"} <= set(w.state))
        boxes = w.object_boxes
        self.assertTrue(np.all(boxes[..., 2] >= boxes[..., 0]))
        self.assertTrue(np.all(boxes[..., 3] >= boxes[..., 1]))

    def test_options_are_checked(self):
        with self.assertRaisesRegex(hoikit.UsageError, "fps"):
            hoikit.handover_world(fps=0)
        with self.assertRaisesRegex(ValueError, "sequence"):
            hoikit.handover_world(3, sequences=3)
        with self.assertRaises(TypeError):
            hoikit.handover_world(no_such=1)

    @unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "HOIKIT_CLI is not the hoikit program")
    def test_same_truth_as_simulate_handover(self):
        w = self.world
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "h")
            done = subprocess.run([CLI, "simulate", "handover", "--out", out, "-q", "--seed", "3",
                                   "--sequences", "1", "--fps", "10"], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(os.path.join(out, "ground_truth", "seq000.jsonl")) as f:
                truth = [json.loads(line) for line in f if line.strip()]
            depth = sorted(os.listdir(os.path.join(out, "depth", "seq000")))
        self.assertEqual(len(truth), len(w.t))
        self.assertEqual(len(depth), w.depth_delivered.sum())
        self.assertEqual([r["state"] for r in truth], list(w.state))
        self.assertEqual([r["gate"] for r in truth], list(w.gate))
        np.testing.assert_array_equal([r["target"] for r in truth], w.target)
        np.testing.assert_array_equal([r["hand_visible"] for r in truth], w.hand_visible)
        np.testing.assert_allclose([r["palm_in_cam_m"] for r in truth], w.palm_in_cam, atol=1e-15)
        np.testing.assert_allclose([r["hand_object_gap_m"] for r in truth], w.hand_object_gap_m,
                                   rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose([[o["box"] for o in r["objects"]] for r in truth],
                                   w.object_boxes, rtol=0, atol=1e-12)
        np.testing.assert_allclose([[o["cam_from_object"] for o in r["objects"]] for r in truth],
                                   w.cam_from_object, rtol=0, atol=1e-15)
        np.testing.assert_array_equal([[o["visible"] for o in r["objects"]] for r in truth],
                                      w.object_visible)


if __name__ == "__main__":
    unittest.main()
