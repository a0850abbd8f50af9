"""Hand model files and arrays from Python: a .hkm file written and read back gives the
same forward pass bit for bit, MANO-named arrays (as a user's MANO pickle holds them)
build the same model, the shape blend shapes are numpy's v_template + shapedirs @ beta,
and broken files or arrays are refused naming the array."""
import os
import tempfile
import unittest

import numpy as np

import hoikit


class HandFilesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.model = hoikit.HandModel.stand_in("right", flat_hand_mean=True)
        cls.rng = np.random.default_rng(8)

    def pose(self):
        return self.rng.normal(0, 0.3, 45), self.rng.normal(0, 1.0, self.model.num_shape)

    def test_hkm_round_trip_is_exact(self):
        pose, shape = self.pose()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "hand.hkm")
            self.model.save(path)
            loaded = hoikit.HandModel.load(path, flat_hand_mean=True)
        a = self.model.forward([0.1, 0.2, 0.3], pose, shape, [0.0, 0.0, 0.4])
        b = loaded.forward([0.1, 0.2, 0.3], pose, shape, [0.0, 0.0, 0.4])
        np.testing.assert_array_equal(a.vertices, b.vertices)
        np.testing.assert_array_equal(a.keypoints, b.keypoints)

    def test_mano_named_arrays_build_the_same_model(self):
        arrays = self.model.arrays()
        self.assertEqual(arrays["posedirs"].shape, (self.model.num_vertices, 3, 135))
        self.assertEqual(arrays["weights"].shape, (self.model.num_vertices, 16))
        np.testing.assert_allclose(arrays["weights"].sum(axis=1), 1.0, atol=1e-9)
        rebuilt = hoikit.HandModel.from_arrays(arrays, mano=False, flat_hand_mean=True)
        pose, shape = self.pose()
        np.testing.assert_array_equal(self.model.forward(hand_pose=pose, shape=shape).vertices,
                                      rebuilt.forward(hand_pose=pose, shape=shape).vertices)
        # The rest pose with a shape: v_template + shapedirs @ beta, in numpy.
        _, beta = self.pose()
        want = arrays["v_template"] + arrays["shapedirs"] @ beta
        np.testing.assert_allclose(rebuilt.forward(shape=beta).vertices, want, atol=1e-12)

    def test_bad_files_and_arrays(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.hkm")
            with open(path, "wb") as f:
                f.write(b"\x80\x04not a model")
            with self.assertRaises(hoikit.BadInputError) as e:
                hoikit.HandModel.load(path)
            self.assertIn("bad.hkm", str(e.exception))
            with self.assertRaises(hoikit.BadInputError):
                hoikit.HandModel.load(os.path.join(tmp, "missing.hkm"))
        arrays = self.model.arrays()
        arrays["posedirs"] = arrays["posedirs"][:, :, :100]
        with self.assertRaisesRegex(ValueError, r"posedirs: expected shape \(V, 3, 135\)"):
            hoikit.HandModel.from_arrays(arrays)
        arrays = self.model.arrays()
        del arrays["hands_mean"]
        with self.assertRaisesRegex(ValueError, "hands_mean: missing"):
            hoikit.HandModel.from_arrays(arrays)
        arrays = self.model.arrays()
        arrays["faces"] = arrays["faces"] + 10 ** 6  # ids outside the vertices
        with self.assertRaises(hoikit.BadInputError) as e:
            hoikit.HandModel.from_arrays(arrays)
        self.assertEqual(e.exception.field, "faces")


if __name__ == "__main__":
    unittest.main()
