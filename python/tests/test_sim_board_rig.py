"""The shared-board rig world as arrays (no images), against closed forms and the CLI:
the visible corners are the projections of the board's corners through each rig
camera to 1e-9 px, cam0 is the reference, a board in full view is visible whole, the
corners keep the board's geometry; and `hoikit simulate board-rig` with the same
options writes the same rig, board poses, corner pixels and visibility counts
(ground_truth/). The CLI is $HOIKIT_CLI (CTest sets it)."""
import csv
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import hoikit

CLI = os.environ.get("HOIKIT_CLI", "")
OPTIONS = dict(seed=2, cameras=3, moments=6, lens_width=480, lens_height=270)
FLAGS = ["--seed", "2", "--cameras", "3", "--views", "6", "--width", "480", "--height", "270"]


def opencv_matrices(path):
    with open(path) as f:
        text = f.read()
    return [np.array([float(x) for x in d.replace("\n", " ").split(",")]).reshape(4, 4)
            for d in re.findall(r"data: \[([^\]]*)\]", text)]


class BoardRigWorldTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hoikit.board_rig_world(**OPTIONS)

    def test_visible_corners_are_projections(self):
        w = self.world
        self.assertEqual(w.pixels.shape, (6, 3, 54, 2))
        np.testing.assert_allclose(w.rig.cameras[0].cam_from_rig.matrix, np.eye(4), rtol=0, atol=1e-15)
        board = w.board.corners_in_board()
        for n in range(6):
            np.testing.assert_allclose(
                board @ w.ref_from_board[n, :3, :3].T + w.ref_from_board[n, :3, 3],
                w.corners_in_ref[n], rtol=0, atol=1e-15)
            for c, rc in enumerate(w.rig.cameras):
                seen = w.visible[n, c]
                np.testing.assert_array_equal(np.isnan(w.pixels[n, c, :, 0]), ~seen)
                if w.full_view[n, c]:
                    self.assertTrue(seen.all())
                if seen.any():
                    px = rc.camera.project(rc.cam_from_rig.transform(w.corners_in_ref[n][seen]))
                    np.testing.assert_allclose(px, w.pixels[n, c][seen], rtol=0, atol=1e-9)
                    self.assertTrue(np.all((px >= -0.5) & (px <= [479.5, 269.5])))
        self.assertEqual(list(w.target_camera[:3]), [-1, 0, 1])
        self.assertGreater(w.visible.sum(), 6 * 54)

    def test_options_are_checked(self):
        with self.assertRaisesRegex(hoikit.UsageError, "cameras"):
            hoikit.board_rig_world(cameras=9)
        with self.assertRaisesRegex(hoikit.UsageError, "moments"):
            hoikit.board_rig_world(moments=0)
        with self.assertRaises(TypeError):
            hoikit.board_rig_world(lens_no_such=1)

    @unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "HOIKIT_CLI is not the hoikit program")
    def test_same_numbers_as_simulate_board_rig(self):
        w = self.world
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "b")
            done = subprocess.run([CLI, "simulate", "board-rig", "--out", out, "-q", *FLAGS],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            truth = os.path.join(out, "ground_truth")
            rig, frame = hoikit.read_rig_yaml(os.path.join(truth, "rig.yaml"))
            self.assertEqual(frame, "ref")
            for ours, theirs in zip(w.rig.cameras, rig.cameras):
                self.assertEqual(ours.name, theirs.name)
                np.testing.assert_allclose(ours.camera.params, theirs.camera.params, rtol=1e-15)
                np.testing.assert_allclose(ours.cam_from_rig.matrix, theirs.cam_from_rig.matrix,
                                           rtol=0, atol=1e-15)
            np.testing.assert_allclose(opencv_matrices(os.path.join(truth, "board_poses.yaml")),
                                       w.ref_from_board, rtol=0, atol=1e-15)
            with open(os.path.join(truth, "visibility.csv")) as f:
                rows = [r for r in csv.reader(f) if r and not r[0].startswith(("#", "moment"))]
            self.assertEqual(len(rows), 6 * 3)
            for moment, camera, _, count, full in rows:
                n, c = int(moment), int(camera[3:])
                self.assertEqual(int(count), w.visible[n, c].sum())
                self.assertEqual(bool(int(full)), w.full_view[n, c])
                path = os.path.join(truth, "calib", camera, f"{n:03d}.csv")
                if int(count) == 0:
                    continue
                corners = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
                index = corners[:, 0].astype(int)
                np.testing.assert_array_equal(index, np.nonzero(w.visible[n, c])[0])
                np.testing.assert_allclose(corners[:, 1:], w.pixels[n, c, index], rtol=0,
                                           atol=1e-12)


if __name__ == "__main__":
    unittest.main()
