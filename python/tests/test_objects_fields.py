"""The object metrics of `hoikit eval object` (a test set with BOP / YCB-Video
conventions, the YCB-Video AUC) and seed 003's interaction fields, against
independent numpy computations: ADD / ADD-S by brute force, the toolbox's VOCap AUC
written from its MATLAB, nearest distances by brute force."""
import unittest

import numpy as np

import hoikit
from test_metrics import random_rotation


def vocap_auc(d, max_d=0.1):
    """YCB-Video toolbox: D(D > max) = inf; accuracy = (1..n) / n over sorted d; the
    finite ones, rec = [0; d; max], prec = [0; acc; acc(end)], made monotonic; AUC =
    sum((rec(i) - rec(i-1)) * prec(i)) over the changes of rec, / max."""
    d = np.sort(np.where(np.asarray(d) > max_d, np.inf, d))
    n = len(d)
    acc = np.arange(1, n + 1) / n
    keep = np.isfinite(d)
    d, acc = d[keep], acc[keep]
    if len(d) == 0:
        return 0.0
    rec = np.concatenate([[0.0], d, [max_d]])
    prec = np.maximum.accumulate(np.concatenate([[0.0], acc, [acc[-1]]]))
    i = np.nonzero(rec[1:] != rec[:-1])[0] + 1
    return float(np.sum((rec[i] - rec[i - 1]) * prec[i]) / max_d)


def add(points, r_est, t_est, r_gt, t_gt):
    return np.linalg.norm(points @ r_est.T + t_est - (points @ r_gt.T + t_gt), axis=1).mean()


def adds(points, r_est, t_est, r_gt, t_gt):
    est, gt = points @ r_est.T + t_est, points @ r_gt.T + t_gt
    return np.linalg.norm(gt[:, None] - est[None], axis=2).min(axis=1).mean()


class ObjectMetricsTest(unittest.TestCase):
    def setUp(self):
        rng = self.rng = np.random.default_rng(11)
        self.models = {1: rng.normal(0, 0.03, (300, 3)), 5: rng.normal(0, 0.05, (200, 3))}
        n = 30
        self.gt_ids = np.column_stack([np.zeros(n, int), np.arange(n), np.where(np.arange(n) % 3, 1, 5)])
        self.gt_r = np.stack([random_rotation(rng) for _ in range(n)])
        self.gt_t = rng.uniform(-0.2, 0.2, (n, 3)) + [0, 0, 0.8]
        small = [random_rotation(rng) for _ in range(n)]
        self.est_r = self.gt_r.copy()
        # Estimates: a small rotation and translation error growing with the index.
        angles = np.linspace(0.0, 0.4, n)
        for i in range(n):
            axis = small[i][:, 0]
            k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
            delta = np.eye(3) + np.sin(angles[i]) * k + (1 - np.cos(angles[i])) * k @ k
            self.est_r[i] = delta @ self.gt_r[i]
        self.est_t = self.gt_t + rng.normal(0, 0.01, (n, 3))

    def test_instances_and_aucs_equal_numpy(self):
        keep = np.arange(30) != 7  # instance 7 has no estimate: a missed detection
        result = hoikit.evaluate_objects(self.gt_ids, self.gt_r, self.gt_t, self.gt_ids[keep],
                                         self.est_r[keep], self.est_t[keep],
                                         models={1: self.models[1], 5: (self.models[5], True)})
        inst = result.instances
        self.assertEqual(len(inst.add), 30)
        order = {tuple(ids): i for i, ids in enumerate(inst.ids.tolist())}
        want_add, want_adds = [], []
        for i in range(30):
            j = order[tuple(self.gt_ids[i].tolist())]
            points = self.models[self.gt_ids[i, 2]]
            if i == 7:
                self.assertFalse(inst.estimated[j])
                self.assertEqual(inst.add[j], np.inf)
                want_add.append(np.inf)
                want_adds.append(np.inf)
                continue
            a = add(points, self.est_r[i], self.est_t[i], self.gt_r[i], self.gt_t[i])
            s = adds(points, self.est_r[i], self.est_t[i], self.gt_r[i], self.gt_t[i])
            self.assertAlmostEqual(inst.add[j], a, delta=1e-12)
            self.assertAlmostEqual(inst.adds[j], s, delta=1e-12)
            self.assertAlmostEqual(inst.translation_error[j],
                                   np.linalg.norm(self.est_t[i] - self.gt_t[i]), delta=1e-15)
            want_add.append(a)
            want_adds.append(s)
        self.assertEqual(result.all.instances, 30)
        self.assertEqual(result.all.missing, 1)
        self.assertAlmostEqual(result.all.add_auc, vocap_auc(want_add), delta=1e-12)
        self.assertAlmostEqual(result.all.adds_auc, vocap_auc(want_adds), delta=1e-12)
        self.assertAlmostEqual(result.all.add_below_2cm, np.mean(np.array(want_add) < 0.02))
        self.assertAlmostEqual(hoikit.ycb_auc(want_add), vocap_auc(want_add), delta=1e-12)
        self.assertAlmostEqual(hoikit.fraction_below(want_adds), np.mean(np.array(want_adds) < 0.02))
        self.assertEqual(sorted(result.per_object), [1, 5])
        self.assertEqual(result.per_object[5].instances, 10)

    def test_bad_input(self):
        gt_r = self.gt_r.copy()
        gt_r[3, 0, 0] = np.nan  # the truth must be finite
        with self.assertRaisesRegex(ValueError, "gt_rotations"):
            hoikit.evaluate_objects(self.gt_ids, gt_r, self.gt_t, self.gt_ids, self.est_r,
                                    self.est_t, models=self.models)
        with self.assertRaisesRegex(ValueError, r"est_translations: expected shape \(N, 3\)"):
            hoikit.evaluate_objects(self.gt_ids, self.gt_r, self.gt_t, self.gt_ids, self.est_r,
                                    self.est_t[:, :2], models=self.models)
        with self.assertRaises(hoikit.BadInputError):  # no model for object 5
            hoikit.evaluate_objects(self.gt_ids, self.gt_r, self.gt_t, self.gt_ids, self.est_r,
                                    self.est_t, models={1: self.models[1]})
        est_t = self.est_t.copy()
        est_t[0] = np.nan  # a non-finite estimate is a failure, as in the C++
        r = hoikit.evaluate_objects(self.gt_ids, self.gt_r, self.gt_t, self.gt_ids, self.est_r,
                                    est_t, models=self.models)
        self.assertEqual(r.all.missing, 1)
        # Fortran-ordered and float32 inputs are converted.
        r2 = hoikit.evaluate_objects(self.gt_ids, np.asfortranarray(self.gt_r),
                                     self.gt_t.astype(np.float32), self.gt_ids, self.est_r,
                                     self.est_t, models=self.models)
        self.assertEqual(r2.all.instances, 30)


class InteractionFieldsTest(unittest.TestCase):
    def test_fields_equal_brute_force_nearest_distances(self):
        rng = np.random.default_rng(5)
        meshes = {"right": rng.normal(0, 0.05, (300, 3)), "left": rng.normal(0, 0.05, (250, 3)) + 0.2,
                  "tool": rng.normal(0, 0.03, (200, 3)) + 0.05, "object": rng.normal(0, 0.04, (150, 3)) + 0.15}
        fields = hoikit.interaction_fields(**meshes)
        self.assertEqual(sorted(fields), ["lo", "ol", "ot", "rt", "to", "tr"])
        letters = {"r": "right", "l": "left", "t": "tool", "o": "object"}
        for name, field in fields.items():
            a, b = meshes[letters[name[0]]], meshes[letters[name[1]]]
            want = np.linalg.norm(a[:, None] - b[None], axis=2).min(axis=1)
            np.testing.assert_allclose(field, want, rtol=0, atol=1e-15)
        clamped = hoikit.interaction_fields(right=meshes["right"], tool=meshes["tool"], clamp=0.02)
        self.assertEqual(sorted(clamped), ["rt", "tr"])
        np.testing.assert_allclose(clamped["rt"], np.minimum(fields["rt"], 0.02), rtol=0, atol=1e-15)

    def test_bad_input(self):
        with self.assertRaisesRegex(ValueError, r"tool: expected shape \(N, 3\)"):
            hoikit.interaction_fields(right=np.zeros((4, 3)), tool=np.zeros((4, 2)))
        with self.assertRaisesRegex(ValueError, "right: not finite"):
            hoikit.interaction_fields(right=np.full((4, 3), np.nan), tool=np.zeros((4, 3)))


if __name__ == "__main__":
    unittest.main()
