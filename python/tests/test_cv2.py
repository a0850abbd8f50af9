"""hoikit's projection against OpenCV itself: cv2.projectPoints (pinhole with 5 and 8
distortion coefficients) and cv2.fisheye.projectPoints, with a rig camera's pose as
rvec/tvec, to 1e-9 px. cv2 is Debian's python3-opencv (scripts/setup.sh's
TEST_PACKAGES); without it the test is skipped."""
import unittest

import numpy as np

import hoikit

try:
    import cv2
except ImportError:  # pragma: no cover - depends on the machine
    cv2 = None


@unittest.skipIf(cv2 is None, "cv2 (python3-opencv) is not installed")
class Cv2ProjectionTest(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(4)
        # Points in front of every camera of the ring (its cameras look at the table).
        self.points_in_rig = rng.uniform(-0.15, 0.15, (400, 3)) + [0.0, 0.0, 0.15]
        self.rig = hoikit.ring_rig(num_cameras=12)
        self.cameras = [
            hoikit.Camera("opencv", 1920, 1080,
                          [1400, 1390, 960.5, 540.25, -0.21, 0.05, 1e-3, -5e-4, 0.01]),
            hoikit.Camera("opencv_rational", 1920, 1080,
                          [1400, 1390, 960, 540, 0.3, -0.1, 1e-3, 2e-4, 0.02, 0.6, -0.05,
                           0.03]),
        ]

    def project_cv2(self, camera, cam_from_rig, points):
        rvec, _ = cv2.Rodrigues(cam_from_rig.rotation_matrix)
        tvec = cam_from_rig.translation.reshape(3, 1)
        k = np.asarray(camera.K, dtype=np.float64)
        dist = np.asarray(camera.distortion, dtype=np.float64)
        if camera.model == "fisheye":
            px, _ = cv2.fisheye.projectPoints(points.reshape(-1, 1, 3), rvec, tvec, k, dist)
        else:
            px, _ = cv2.projectPoints(points, rvec, tvec, k, dist)
        return px.reshape(-1, 2)

    def test_pinhole_models_equal_cv2_project_points_to_1e9_px(self):
        for camera in self.cameras:
            for rig_camera in self.rig.cameras[:4]:
                with self.subTest(model=camera.model, camera=rig_camera.name):
                    pose = rig_camera.cam_from_rig
                    ours = camera.project(pose.transform(self.points_in_rig))
                    theirs = self.project_cv2(camera, pose, self.points_in_rig)
                    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9)

    def test_ring_rig_cameras_equal_cv2(self):
        for rig_camera in self.rig.cameras:
            with self.subTest(camera=rig_camera.name):
                pose = rig_camera.cam_from_rig
                ours = rig_camera.camera.project(pose.transform(self.points_in_rig))
                theirs = self.project_cv2(rig_camera.camera, pose, self.points_in_rig)
                np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9)

    def test_fisheye_equals_cv2_fisheye_to_1e9_px(self):
        camera = hoikit.Camera("fisheye", 1920, 1080,
                               [700, 701, 960, 540, 0.05, -0.01, 0.002, -1e-4])
        pose = self.rig.cameras[0].cam_from_rig
        ours = camera.project(pose.transform(self.points_in_rig))
        theirs = self.project_cv2(camera, pose, self.points_in_rig)
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9)


if __name__ == "__main__":
    unittest.main()
