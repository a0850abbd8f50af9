"""The bindings against hoikit's own command line, on files this test writes:
- the FreiHAND metrics of evaluate_hands equal `hoikit eval hand --json` to 1e-12;
- triangulate_robust on a 12-camera session equals `hoikit hands triangulate`'s
  hands/keypoints3d.jsonl (the same batch, seeds and adaptive pass, so to 1e-12 m).
The CLI is $HOIKIT_CLI (CTest sets it to the build's hoikit); skipped when unset."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import hoikit

CLI = os.environ.get("HOIKIT_CLI", "")


def run_cli(*args):
    done = subprocess.run([CLI, *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"hoikit {' '.join(args)} exited {done.returncode}: {done.stderr}")
    return done.stdout


@unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "HOIKIT_CLI is not the hoikit program")
class CliParityTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.rng = np.random.default_rng(17)

    def tearDown(self):
        self.tmp.cleanup()

    def test_freihand_metrics_equal_eval_hand_to_1e12(self):
        frames, rng = 40, self.rng
        gt_v = rng.normal(0, 0.04, (frames, 778, 3)) + [0.0, 0.0, 0.5]
        pred_v = gt_v + rng.normal(0, 0.006, gt_v.shape) + [0.01, 0.0, 0.0]
        gt_k = rng.normal(0, 0.04, (frames, 21, 3)) + [0.0, 0.0, 0.5]
        pred_k = 1.05 * gt_k + rng.normal(0, 0.008, gt_k.shape)
        for name, k, v in [("gt", gt_k, gt_v), ("pred", pred_k, pred_v)]:
            with open(os.path.join(self.dir, name + ".json"), "w") as f:
                json.dump([k.tolist(), v.tolist()], f)  # repr floats: read back exactly
        cli = json.loads(run_cli("eval", "hand", "--pred", os.path.join(self.dir, "pred.json"),
                                 "--gt", os.path.join(self.dir, "gt.json"), "--json"))
        s = hoikit.evaluate_hands(gt_k, pred_k, gt_v, pred_v)
        self.assertEqual(cli["frames"], frames)
        self.assertEqual(cli["evaluated_frames"], s.num_evaluated)
        errors = {"mpjpe": s.keypoints, "rr_mpjpe": s.keypoints_root_relative,
                  "pa_mpjpe": s.keypoints_pa, "sc_tr_mpjpe": s.keypoints_scale_translation,
                  "mpvpe": s.vertices, "pa_mpvpe": s.vertices_pa}
        for key, error in errors.items():
            with self.subTest(metric=key):
                self.assertGreater(error.mean, 1e-3)  # a real error, not a zero
                self.assertAlmostEqual(cli[key + "_mm"], error.mean * 1e3, delta=1e-12)
                self.assertAlmostEqual(cli[key + "_auc"], error.auc, delta=1e-12)
        for k, threshold in enumerate(s.fscore_thresholds):
            mm = f"{threshold * 1e3:.0f}"
            self.assertAlmostEqual(cli[f"f_at_{mm}mm"], s.fscore[k], delta=1e-12)
            self.assertAlmostEqual(cli[f"f_at_{mm}mm_unaligned"], s.fscore_unaligned[k],
                                   delta=1e-12)

    def write_session(self, rig, pixels, scores):
        """rig.yaml and keypoints/<camera>.jsonl, one right hand per frame; frames are
        synchronised by their numbers (no timestamps)."""
        frames = pixels.shape[0]
        hoikit.write_rig_yaml(os.path.join(self.dir, "rig.yaml"), rig)
        os.makedirs(os.path.join(self.dir, "keypoints"))
        for v, camera in enumerate(rig.cameras):
            with open(os.path.join(self.dir, "keypoints", camera.name + ".jsonl"), "w") as f:
                for frame in range(frames):
                    keypoints = [None if scores[frame, k, v] == 0 else
                                 [*pixels[frame, k, v].tolist(), float(scores[frame, k, v])]
                                 for k in range(21)]
                    f.write(json.dumps({"frame": frame, "camera": camera.name, "hands": [
                        {"side": "right", "score": 1.0, "keypoints": keypoints}]}) + "\n")

    def test_twelve_camera_triangulation_equals_hands_triangulate(self):
        rig = hoikit.ring_rig(num_cameras=12)
        frames, rng = 6, self.rng
        truth = rng.uniform(-0.1, 0.1, (frames, 21, 3)) + [0.0, 0.0, 0.15]
        pixels = np.stack([c.camera.project(c.cam_from_rig.transform(truth.reshape(-1, 3)))
                           for c in rig.cameras], axis=1).reshape(frames, 21, 12, 2)
        pixels += rng.normal(0, 1.5, pixels.shape)
        gross = rng.random(pixels.shape[:3]) < 0.2
        pixels[gross] += rng.uniform(40, 120, (gross.sum(), 2))
        scores = rng.uniform(0.5, 1.0, pixels.shape[:3])
        scores[rng.random(scores.shape) < 0.05] = 0.0  # not detected
        pixels[scores == 0] = np.nan
        self.write_session(rig, pixels, scores)
        run_cli("hands", "triangulate", self.dir)

        ours = hoikit.triangulate_robust(rig, pixels.reshape(-1, 12, 2),
                                         scores.reshape(-1, 12))
        points = ours.points_in_rig.reshape(frames, 21, 3)
        ok = ours.ok.reshape(frames, 21)
        valid = ours.valid.reshape(frames, 21, 12)
        with open(os.path.join(self.dir, "hands", "keypoints3d.jsonl")) as f:
            lines = [json.loads(line) for line in f]
        self.assertEqual([line["frame"] for line in lines], list(range(frames)))
        compared = 0
        for line in lines:
            frame, hand = line["frame"], line["hands"][0]
            for k, point in enumerate(hand["keypoints"]):
                self.assertEqual(point is not None, bool(ok[frame, k]))
                if point is None:
                    continue
                np.testing.assert_allclose(point[:3], points[frame, k], rtol=0, atol=1e-12)
                self.assertEqual(point[4], int(valid[frame, k].sum()))
                compared += 1
            for v, camera in enumerate(rig.cameras):
                flags = hand["valid"].get(camera.name)
                if flags is not None:
                    self.assertEqual(flags, valid[frame, :, v].astype(int).tolist())
        self.assertGreater(compared, frames * 21 * 0.9)
        error = np.linalg.norm(points[ok] - truth[ok], axis=1)
        self.assertLess(np.median(error), 2e-3)  # and both are right, not merely equal


if __name__ == "__main__":
    unittest.main()
