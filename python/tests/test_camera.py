"""hoikit.Camera against OpenCV's projection formulas (numpy), finite differences and
its own inverse."""
import unittest

import numpy as np

import hoikit
from helpers import fisheye_project, opencv_project


class CameraTest(unittest.TestCase):
    def setUp(self):
        self.rng = np.random.default_rng(1)
        self.points = np.column_stack([self.rng.uniform(-0.3, 0.3, (500, 2)),
                                       self.rng.uniform(0.5, 2.0, 500)])
        self.opencv = hoikit.Camera("opencv", 1920, 1080,
                                    [1400, 1390, 960.5, 540.25, -0.21, 0.05, 1e-3, -5e-4, 0.01])
        self.rational = hoikit.Camera("opencv_rational", 1920, 1080,
                                      [1400, 1390, 960, 540, 0.3, -0.1, 1e-3, 2e-4, 0.02,
                                       0.6, -0.05, 0.03])
        self.fisheye = hoikit.Camera("fisheye", 1920, 1080,
                                     [700, 701, 960, 540, 0.05, -0.01, 0.002, -1e-4])

    def test_projection_equals_opencv_formulas_to_1e9_px(self):
        for cam, reference in [(self.opencv, opencv_project), (self.rational, opencv_project),
                               (self.fisheye, fisheye_project)]:
            with self.subTest(model=cam.model):
                px = cam.project(self.points)
                self.assertEqual(px.shape, (500, 2))
                np.testing.assert_allclose(px, reference(self.points, cam.params),
                                           rtol=0, atol=1e-9)

    def test_jacobians_match_central_differences(self):
        px, d_point, d_params = self.opencv.project_jacobian(self.points[:20], params=True)
        np.testing.assert_allclose(px, self.opencv.project(self.points[:20]), rtol=0, atol=1e-9)
        h = 1e-6
        for c in range(3):
            step = np.zeros(3)
            step[c] = h
            numeric = (self.opencv.project(self.points[:20] + step)
                       - self.opencv.project(self.points[:20] - step)) / (2 * h)
            np.testing.assert_allclose(d_point[:, :, c], numeric, rtol=1e-6, atol=1e-3)
        params = self.opencv.params
        for j in range(len(params)):
            hp = 1e-6 * max(1.0, abs(params[j]))
            plus, minus = params.copy(), params.copy()
            plus[j] += hp
            minus[j] -= hp
            numeric = (opencv_project(self.points[:20], plus)
                       - opencv_project(self.points[:20], minus)) / (2 * hp)
            np.testing.assert_allclose(d_params[:, :, j], numeric, rtol=1e-5, atol=1e-4)

    def test_unproject_inverts_project(self):
        for cam in [self.opencv, self.rational, self.fisheye]:
            with self.subTest(model=cam.model):
                xy, valid = cam.unproject(cam.project(self.points))
                self.assertTrue(valid.all())
                np.testing.assert_allclose(xy, self.points[:, :2] / self.points[:, 2:],
                                           rtol=0, atol=1e-10)

    def test_layouts_and_dtypes_give_the_same_pixels(self):
        reference = self.opencv.project(self.points)
        fortran = np.asfortranarray(self.points)
        strided = np.column_stack([self.points, np.ones(500)])[:, :3]
        for array in [fortran, strided, self.points.tolist()]:
            np.testing.assert_array_equal(self.opencv.project(array), reference)
        np.testing.assert_allclose(self.opencv.project(self.points.astype(np.float32)),
                                   reference, atol=1e-3)

    def test_bad_arrays_name_the_argument_and_shape(self):
        with self.assertRaisesRegex(ValueError, r"points_in_cam: expected shape \(N, 3\), got \(4, 2\)"):
            self.opencv.project(np.ones((4, 2)))
        behind = self.points[:3].copy()
        behind[1, 2] = -0.5
        with self.assertRaisesRegex(ValueError, r"points_in_cam\[1\].*in front"):
            self.opencv.project(behind)
        nan = self.points[:3].copy()
        nan[2, 0] = np.nan
        with self.assertRaisesRegex(ValueError, "points_in_cam: not finite"):
            self.opencv.project(nan)

    def test_invalid_camera_is_bad_input(self):
        with self.assertRaises(hoikit.BadInputError) as caught:
            hoikit.Camera("opencv", 640, 480, [500, 500, 320])
        self.assertEqual(caught.exception.exit_code, 3)
        with self.assertRaisesRegex(ValueError, "model: expected"):
            hoikit.Camera("pinhole", 640, 480, [500] * 9)

    def test_pinhole_matrix_and_repr(self):
        cam = hoikit.Camera.pinhole(640, 480, 500, 501, 320, 240)
        np.testing.assert_array_equal(cam.K, [[500, 0, 320], [0, 501, 240], [0, 0, 1]])
        np.testing.assert_array_equal(cam.distortion, np.zeros(5))
        self.assertIn("Camera(model='opencv', width=640", repr(cam))
        self.assertEqual(hoikit.num_params("opencv_rational"), 12)


if __name__ == "__main__":
    unittest.main()
