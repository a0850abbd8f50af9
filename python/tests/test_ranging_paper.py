"""Seed 000's models 2-4 from Python on synthetic frontal hands at known distances: the
SNN fitted on average hands ranges average hands (models 2, 3), a 15 % larger hand
comes out 15 % too near, and Algorithm 1's calibration of that subject corrects it
(model 4)."""
import unittest

import numpy as np

import hoikit
import test_ranging


class PaperModelsTest(unittest.TestCase):
    frames = test_ranging.RangingTest.frames

    @classmethod
    def setUpClass(cls):
        test_ranging.RangingTest.setUpClass.__func__(cls)
        fit_distances = np.linspace(0.15, 1.1, 40)
        pixels, centres = cls.frames(cls, fit_distances)
        cls.ranging = hoikit.fit_paper_ranging(cls.camera, pixels, np.linalg.norm(centres, axis=1))

    def test_snn_is_fitted(self):
        self.assertGreaterEqual(self.ranging.snn_degree, 1)
        self.assertLess(self.ranging.snn_cv_rmse, 0.1)  # a polynomial in the palm size
        self.assertIsNone(self.ranging.subject)

    def test_models_2_and_3_range_the_average_hand(self):
        pixels, centres = self.frames([0.25, 0.45, 0.7, 0.95])
        truth = np.linalg.norm(centres, axis=1)
        for model in (1, 2, 3):
            with self.subTest(model=model):
                r = hoikit.range_paper_model(self.camera, pixels, self.ranging, model)
                self.assertTrue(r.ok.all())
                np.testing.assert_allclose(r.distance, truth, rtol=0.03)
        r = hoikit.range_paper_model(self.camera, pixels, self.ranging, 2)
        np.testing.assert_allclose(r.shallow, truth, rtol=0.1)  # the SNN alone, less exact

    def test_model4_corrects_a_larger_hand_with_its_calibration(self):
        average = self.keypoints
        try:
            self.keypoints = average * 1.15
            pixels, centres = self.frames([0.3, 0.5, 0.8])
            # Algorithm 1 records frames whose keypoints' box is centred in the image.
            centred, _ = self.frames([0.4], offset=(0.0, 0.0))
            box_centre = (centred[0].min(0) + centred[0].max(0)) / 2 - [640.0, 360.0]
            calibration_pixels, _ = self.frames([0.4] * 8, offset=-box_centre * 0.4 / 900.0)
        finally:
            self.keypoints = average
        truth = np.linalg.norm(centres, axis=1)
        r2 = hoikit.range_paper_model(self.camera, pixels, self.ranging, 2)
        self.assertTrue(np.all(r2.distance < truth * 0.92))  # the big hand looks near
        r4 = hoikit.range_paper_model(self.camera, pixels, self.ranging, 4)
        self.assertEqual(hoikit.range_status_names()[r4.status[0]], "no_calibration")
        self.ranging.subject = hoikit.calibrate_palm(self.camera, calibration_pixels, 0.4)
        try:
            r4 = hoikit.range_paper_model(self.camera, pixels, self.ranging, 4)
        finally:
            self.ranging.subject = None
        self.assertTrue(r4.ok.all())
        np.testing.assert_allclose(r4.distance, truth, rtol=0.04)

    def test_bad_input(self):
        pixels, centres = self.frames([0.3, 0.5])
        with self.assertRaisesRegex(ValueError, r"distances: expected shape \(F,\)"):
            hoikit.fit_paper_ranging(self.camera, pixels, [0.3])
        with self.assertRaisesRegex(ValueError, "distances: not finite"):
            hoikit.fit_paper_ranging(self.camera, pixels, [0.3, np.nan])
        with self.assertRaisesRegex(ValueError, r"keypoints_px: expected shape \(F, 21, 2\)"):
            hoikit.range_paper_model(self.camera, pixels[:, :20], self.ranging, 2)
        with self.assertRaisesRegex(ValueError, "model"):
            hoikit.range_paper_model(self.camera, pixels, self.ranging, 5)
        with self.assertRaises(hoikit.BadInputError):  # too few frames to fit
            hoikit.fit_paper_ranging(self.camera, pixels, np.linalg.norm(centres, axis=1))


if __name__ == "__main__":
    unittest.main()
