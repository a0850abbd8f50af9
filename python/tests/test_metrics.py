"""The hand metrics of `hoikit eval hand` from Python against an independent numpy
implementation of FreiHAND's eval.py (align_w_scale with scipy's orthogonal_procrustes,
EvalUtil's per-keypoint means and PCK/AUC), and BOP's pose errors against their
definitions."""
import unittest

import numpy as np

import hoikit


def align_w_scale(gt, pred):
    """FreiHAND's align_w_scale(mtx1=gt, mtx2=pred), scipy's orthogonal_procrustes
    written out: R = U V^T of svd(A^T B), scale = sum of singular values."""
    t1, t2 = gt.mean(0), pred.mean(0)
    a, b = gt - t1, pred - t2
    s1, s2 = np.linalg.norm(a) + 1e-8, np.linalg.norm(b) + 1e-8
    a, b = a / s1, b / s2
    u, w, vt = np.linalg.svd((b.T @ a).T)
    r, s = u @ vt, w.sum()
    return (b @ r.T) * s * s1 + t1


def mean_and_auc(errors, thresholds):
    """EvalUtil: mean over keypoints of per-keypoint mean errors; per-keypoint PCK
    curves, AUC = trapz(pck, t) / trapz(1, t), averaged over keypoints."""
    mean = errors.mean(axis=0).mean()
    pck = np.stack([(errors <= t).mean(axis=0) for t in thresholds])  # (T, K)
    auc = np.mean([np.trapz(pck[:, k], thresholds) / np.trapz(np.ones_like(thresholds), thresholds)
                   for k in range(errors.shape[1])])
    return mean, auc, pck.mean(axis=1)


def random_rotation(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class HandMetricsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rng = np.random.default_rng(10)
        frames = 300
        cls.gt = rng.uniform(-0.08, 0.08, (frames, 21, 3)) + [0.0, 0.0, 0.6]
        pred = []
        for f in range(frames):
            r, s = random_rotation(rng), rng.uniform(0.9, 1.1)
            noisy = cls.gt[f] + rng.normal(0, 0.006, (21, 3))
            pred.append((noisy - noisy.mean(0)) @ r.T * s + noisy.mean(0) + rng.normal(0, 0.02, 3))
        cls.pred = np.array(pred)
        cls.thresholds = np.linspace(0.0, 0.05, 100)

    def test_freihand_metrics_equal_numpy_to_1e12(self):
        summary = hoikit.evaluate_hands(self.gt, self.pred)
        self.assertEqual((summary.num_frames, summary.num_evaluated), (300, 300))
        np.testing.assert_allclose(summary.keypoints.thresholds, self.thresholds, atol=1e-15)
        absolute = np.linalg.norm(self.gt - self.pred, axis=2)
        aligned = np.array([align_w_scale(g, p) for g, p in zip(self.gt, self.pred)])
        pa = np.linalg.norm(self.gt - aligned, axis=2)
        root_relative = np.linalg.norm((self.gt - self.gt[:, :1]) - (self.pred - self.pred[:, :1]), axis=2)
        for name, errors in [("keypoints", absolute), ("keypoints_pa", pa),
                             ("keypoints_root_relative", root_relative)]:
            with self.subTest(metric=name):
                mean, auc, pck = mean_and_auc(errors, self.thresholds)
                got = getattr(summary, name)
                self.assertAlmostEqual(got.mean, mean, delta=1e-12)
                self.assertAlmostEqual(got.auc, auc, delta=1e-12)
                np.testing.assert_allclose(got.pck, pck, atol=1e-12)
        np.testing.assert_allclose(hoikit.align_pa(self.gt[0], self.pred[0]),
                                   align_w_scale(self.gt[0], self.pred[0]), atol=1e-12)
        self.assertIn("HandEvalSummary(num_frames=300", repr(summary))

    def test_failed_frames_are_left_out(self):
        pred = self.pred.copy()
        pred[7, 3, 1] = np.nan
        summary = hoikit.evaluate_hands(self.gt, pred, pa_convention="proper_rotation")
        self.assertEqual(summary.failed_frames, [7])
        self.assertEqual(summary.num_evaluated, 299)
        keep = np.arange(300) != 7
        mean, _, _ = mean_and_auc(np.linalg.norm(self.gt[keep] - pred[keep], axis=2), self.thresholds)
        self.assertAlmostEqual(summary.keypoints.mean, mean, delta=1e-12)
        self.assertEqual(summary.pa_convention, hoikit.PaConvention.proper_rotation)
        with self.assertRaisesRegex(ValueError, r"pred_keypoints: expected shape \(F, 21, 3\)"):
            hoikit.evaluate_hands(self.gt, pred[:, :20])
        with self.assertRaises(hoikit.UsageError):
            hoikit.evaluate_hands(self.gt, self.pred, pck_steps=0)


class PoseErrorTest(unittest.TestCase):
    def test_add_adds_and_rotation_error(self):
        rng = np.random.default_rng(11)
        points = rng.uniform(-0.05, 0.05, (400, 3))
        r_gt, t_gt = random_rotation(rng), np.array([0.0, 0.1, 0.7])
        r_est, t_est = random_rotation(rng), t_gt + [0.003, 0, -0.002]
        gt_posed, est_posed = points @ r_gt.T + t_gt, points @ r_est.T + t_est
        add = np.linalg.norm(gt_posed - est_posed, axis=1).mean()
        adds = np.min(np.linalg.norm(gt_posed[:, None] - est_posed[None], axis=2), axis=1).mean()
        self.assertAlmostEqual(hoikit.add_error(r_est, t_est, r_gt, t_gt, points), add, delta=1e-12)
        self.assertAlmostEqual(hoikit.adds_error(r_est, t_est, r_gt, t_gt, points), adds, delta=1e-12)
        angle = np.arccos(np.clip((np.trace(r_est @ r_gt.T) - 1) / 2, -1, 1))
        self.assertAlmostEqual(hoikit.rotation_error(r_est, r_gt), angle, delta=1e-9)
        diameter = np.max(np.linalg.norm(points[:, None] - points[None], axis=2))
        self.assertAlmostEqual(hoikit.model_diameter(points), diameter, delta=1e-12)


if __name__ == "__main__":
    unittest.main()
