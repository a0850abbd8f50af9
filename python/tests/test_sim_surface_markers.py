"""The surface-markers world (seed 003 C.1) as arrays, against closed forms and the CLI:
without noise the truth maps the body-frame markers onto the object-frame ones exactly;
every marker centre minus marker_radius along some face's normal lies inside that face;
the mesh is closed; the noise has the asked σ; and `hoikit simulate object-markers`
with the same options writes the same mesh, markers and truth (object.ply,
markers.csv, truth.yaml). The CLI is $HOIKIT_CLI (CTest sets it)."""
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import hoikit

CLI = os.environ.get("HOIKIT_CLI", "")


def on_face_after_radius(point, vertices, faces, radius, tol=1e-9):
    """True when point - radius * n lies inside some face (n its outward unit normal)."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    q = point - radius * n
    in_plane = np.abs(np.sum((q - a) * n, axis=1)) < tol
    inside = np.ones(len(faces), bool)
    for p0, p1 in ((a, b), (b, c), (c, a)):
        inside &= np.sum(np.cross(p1 - p0, q - p0) * n, axis=1) >= -tol
    return bool(np.any(in_plane & inside))


def closed(faces):
    """Every directed edge appears once and its reverse once."""
    edges = {}
    for f in faces:
        for i in range(3):
            e = (int(f[i]), int(f[(i + 1) % 3]))
            edges[e] = edges.get(e, 0) + 1
    return all(n == 1 and edges.get((e[1], e[0])) == 1 for e, n in edges.items())


class SurfaceMarkersWorldTest(unittest.TestCase):
    def test_noiseless_truth_maps_body_onto_object(self):
        for shape in hoikit.object_shape_names():
            with self.subTest(shape=shape):
                w = hoikit.surface_markers_world(shape=shape, noise=0.0, seed=4, markers=20)
                self.assertEqual(w.in_object.shape, (20, 3))
                np.testing.assert_allclose(w.object_from_body.transform(w.in_body), w.in_object,
                                           rtol=0, atol=1e-12)
                self.assertTrue(closed(w.faces))
                for p in w.in_object:
                    self.assertTrue(on_face_after_radius(p, w.vertices, w.faces, 0.004))
                vertices, faces = hoikit.object_shape_mesh(shape)
                np.testing.assert_array_equal(vertices, w.vertices)
                np.testing.assert_array_equal(faces, w.faces)

    def test_noise_has_the_asked_sigma(self):
        w = hoikit.surface_markers_world(markers=3000, noise=0.002, seed=2)
        residual = w.object_from_body.inverse().transform(w.in_object) - w.in_body
        self.assertAlmostEqual(np.std(residual), 0.002, delta=0.0001)
        self.assertLess(abs(np.mean(residual)), 0.0001)

    def test_options_are_checked(self):
        with self.assertRaisesRegex(hoikit.UsageError, "markers"):
            hoikit.surface_markers_world(markers=0)
        with self.assertRaisesRegex(hoikit.UsageError, "shape"):
            hoikit.surface_markers_world(shape="sphere")
        with self.assertRaisesRegex(hoikit.UsageError, "noise"):
            hoikit.surface_markers_world(noise=-1.0)

    @unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "HOIKIT_CLI is not the hoikit program")
    def test_same_numbers_as_simulate_object_markers(self):
        w = hoikit.surface_markers_world(shape="tool", markers=9, noise=0.001, seed=3)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "o")
            done = subprocess.run([CLI, "simulate", "object-markers", "--out", out, "-q",
                                   "--shape", "tool", "--markers", "9", "--noise", "1",
                                   "--seed", "3"], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            markers = np.loadtxt(os.path.join(out, "markers.csv"), delimiter=",", comments="#",
                                 skiprows=1)
            np.testing.assert_array_equal(markers[:, 0], np.arange(9))
            np.testing.assert_allclose(markers[:, 1:], w.in_body, rtol=0, atol=1e-15)
            with open(os.path.join(out, "truth.yaml")) as f:
                data = re.search(r"data: \[([^\]]*)\]", f.read()).group(1)
            truth = np.array([float(x) for x in data.replace("\n", " ").split(",")]).reshape(4, 4)
            np.testing.assert_allclose(truth, w.object_from_body.matrix, rtol=0, atol=1e-15)
            with open(os.path.join(out, "object.ply")) as f:
                lines = f.read().splitlines()
            body = lines[lines.index("end_header") + 1:]
            v = len(w.vertices)
            np.testing.assert_allclose(np.array([l.split() for l in body[:v]], float),
                                       w.vertices, rtol=0, atol=1e-7)  # PLY float: 32 bits
            faces = np.array([l.split() for l in body[v:]], int)
            np.testing.assert_array_equal(faces[:, 0], 3)
            np.testing.assert_array_equal(faces[:, 1:], w.faces)


if __name__ == "__main__":
    unittest.main()
