"""The hand model's forward pass from Python against closed forms: the rest pose is the
template, a global rotation turns the hand about its wrist joint, a translation moves
it, the shape blend shapes are linear."""
import unittest

import numpy as np

import hoikit


def rotation(axis_angle):
    angle = np.linalg.norm(axis_angle)
    k = np.asarray(axis_angle) / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


class HandModelTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.model = hoikit.HandModel.stand_in("right", flat_hand_mean=True)

    def test_rest_pose_is_the_template(self):
        rest = self.model.forward()
        self.assertEqual(rest.vertices.shape, (self.model.num_vertices, 3))
        self.assertEqual(rest.keypoints.shape, (21, 3))
        np.testing.assert_allclose(rest.vertices, self.model.template_vertices, atol=1e-12)
        np.testing.assert_array_equal(rest.keypoints[0], rest.joints[0])  # the wrist

    def test_global_rotation_and_translation(self):
        rest = self.model.forward()
        w, t = np.array([0.3, -0.5, 0.8]), np.array([0.1, -0.2, 0.6])
        moved = self.model.forward(global_rotation=w, translation=t)
        r, j0 = rotation(w), rest.joints[0]
        np.testing.assert_allclose(moved.vertices, (rest.vertices - j0) @ r.T + j0 + t, atol=1e-12)
        np.testing.assert_allclose(moved.keypoints, (rest.keypoints - j0) @ r.T + j0 + t, atol=1e-12)

    def test_shape_is_linear_and_pose_bends_fingers(self):
        rest = self.model.forward()
        beta = np.zeros(self.model.num_shape)
        beta[0] = 0.5
        one = self.model.forward(shape=beta).vertices - rest.vertices
        two = self.model.forward(shape=2 * beta).vertices - rest.vertices
        self.assertGreater(np.abs(one).max(), 1e-4)
        np.testing.assert_allclose(two, 2 * one, atol=1e-12)
        pose = np.zeros(self.model.hand_pose_size)
        pose[3 * 3 + 2] = 1.0  # bend one joint of the second finger chain
        bent = self.model.forward(hand_pose=pose)
        np.testing.assert_array_equal(bent.keypoints[0], rest.keypoints[0])
        self.assertGreater(np.linalg.norm(bent.keypoints - rest.keypoints, axis=1).max(), 5e-3)

    def test_wrong_sizes(self):
        with self.assertRaises(hoikit.UsageError):
            self.model.forward(hand_pose=np.zeros(7))
        with self.assertRaisesRegex(ValueError, r"translation: expected shape \(3,\)"):
            self.model.forward(translation=[0.0, 1.0])


if __name__ == "__main__":
    unittest.main()
