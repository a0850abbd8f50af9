"""Rig and intrinsics files through Python: exact round trips, the ring rig's geometry
(every camera looks at its target), and errors that name the file and key."""
import os
import tempfile
import unittest

import numpy as np

import hoikit


class CalibrationIoTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.rig = hoikit.ring_rig(num_cameras=6, radius_m=1.2, target=[0.0, 0.0, 0.1])

    def tearDown(self):
        self.dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def test_ring_rig_looks_at_its_target(self):
        self.assertEqual(self.rig.names, [f"cam{i:02d}" for i in range(6)])
        for cam in self.rig.cameras:
            target_in_cam = cam.cam_from_rig.transform([[0.0, 0.0, 0.1]])[0]
            np.testing.assert_allclose(target_in_cam[:2], 0.0, atol=1e-12)
            centre = cam.cam_from_rig.inverse().translation
            self.assertAlmostEqual(np.hypot(centre[0], centre[1]), 1.2, places=12)
            self.assertAlmostEqual(target_in_cam[2], np.linalg.norm(centre - [0, 0, 0.1]), places=12)

    def test_rig_round_trip_is_exact(self):
        hoikit.write_rig_yaml(self.path("rig.yaml"), self.rig, frame="box")
        rig, frame = hoikit.read_rig_yaml(self.path("rig.yaml"))
        self.assertEqual(frame, "box")
        self.assertEqual(rig.names, self.rig.names)
        for a, b in zip(rig.cameras, self.rig.cameras):
            np.testing.assert_array_equal(a.camera.params, b.camera.params)
            np.testing.assert_allclose(a.cam_from_rig.matrix, b.cam_from_rig.matrix,
                                       rtol=0, atol=1e-15)
        self.assertIsNone(rig.find("nope"))
        self.assertEqual(rig.find("cam03").name, "cam03")

    def test_intrinsics_round_trip_is_exact(self):
        cam = hoikit.Camera("opencv", 1920, 1080, [1400.123456789, 1399.5, 960.1, 540.2,
                                                   -0.2, 0.05, 1e-3, -2e-4, 0.01])
        hoikit.write_intrinsics_yaml(self.path("cam.yaml"), cam)
        back = hoikit.read_intrinsics_yaml(self.path("cam.yaml"))
        np.testing.assert_array_equal(back.params, cam.params)
        self.assertEqual((back.model, back.width, back.height), ("opencv", 1920, 1080))

    def test_rig_built_in_python(self):
        pose = hoikit.Rigid3(np.eye(3), [0.1, 0.0, 0.0])
        rig = hoikit.Rig([hoikit.RigCamera("a", hoikit.Camera.pinhole(640, 480, 500, 500, 320, 240), pose)])
        hoikit.write_rig_yaml(self.path("one.yaml"), rig)
        back, _ = hoikit.read_rig_yaml(self.path("one.yaml"))
        np.testing.assert_array_equal(back.cameras[0].cam_from_rig.translation, [0.1, 0, 0])

    def test_errors_name_the_file_and_key(self):
        with self.assertRaises(hoikit.BadInputError) as caught:
            hoikit.read_rig_yaml(self.path("missing.yaml"))
        self.assertEqual(caught.exception.file, self.path("missing.yaml"))
        hoikit.write_rig_yaml(self.path("rig.yaml"), self.rig)
        with open(self.path("rig.yaml")) as f:
            text = f.read()
        with open(self.path("bad.yaml"), "w") as f:
            f.write(text.replace("camera_matrix", "camera_matrx", 1))
        with self.assertRaises(hoikit.BadInputError) as caught:
            hoikit.read_rig_yaml(self.path("bad.yaml"))
        self.assertEqual(caught.exception.file, self.path("bad.yaml"))
        self.assertIn("camera_matrix", str(caught.exception))
        self.assertEqual(caught.exception.exit_code, 3)


if __name__ == "__main__":
    unittest.main()
