"""Synchronisation from Python: three 30 fps cameras with known clock offsets and
jitter; the offsets and every row's frames must come back."""
import unittest

import numpy as np

import hoikit


class SyncTest(unittest.TestCase):
    def test_offsets_and_rows(self):
        rng = np.random.default_rng(9)
        period, n = 1 / 30, 120
        capture = np.arange(n) * period  # reference-clock capture times
        offsets = [0.0, 0.006, -0.004]
        times = [capture + o + rng.normal(0, 0.0005, n) for o in offsets]
        times[2] = np.delete(times[2], 50)  # camera 2 dropped frame 50
        frames = [list(range(n)), list(range(1000, 1000 + n)),
                  [i for i in range(n) if i != 50]]
        r = hoikit.synchronise(times, frames=frames, cameras=["a", "b", "c"])
        self.assertEqual([s.camera for s in r.streams], ["a", "b", "c"])
        for s, o in zip(r.streams, offsets):
            self.assertAlmostEqual(s.offset, o, delta=0.001)
        self.assertEqual(r.row_frames.shape, (n, 3))
        np.testing.assert_array_equal(r.row_frames[:, 0], np.arange(n))
        np.testing.assert_array_equal(r.row_frames[:, 1], np.arange(1000, 1000 + n))
        self.assertEqual(r.row_frames[50, 2], -1)
        self.assertEqual(r.streams[2].missing, 1)
        self.assertAlmostEqual(r.frame_period, period, delta=1e-3)
        self.assertTrue(r.period_ambiguous)  # no shared event

    def test_bad_input(self):
        with self.assertRaises(hoikit.BadInputError):
            hoikit.synchronise([np.array([0.0])])
        with self.assertRaises(hoikit.UsageError) as caught:
            hoikit.synchronise([np.arange(5.0), np.arange(5.0)], tolerance=-1.0)
        self.assertEqual(caught.exception.field, "tolerance")


if __name__ == "__main__":
    unittest.main()
