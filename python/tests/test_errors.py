"""hoikit::Error arrives as the Python exception of its exit-code category, with the
file, line, field and hint."""
import unittest

import hoikit
from hoikit import _hoikit


class ErrorsTest(unittest.TestCase):
    def test_each_kind_maps_to_its_class(self):
        for kind, cls in [(1, hoikit.InternalError), (2, hoikit.UsageError),
                          (3, hoikit.BadInputError), (4, hoikit.IoError)]:
            with self.subTest(kind=kind):
                with self.assertRaises(cls) as caught:
                    _hoikit._raise_test_error(kind, "rig.yaml", 12, "cameras.left")
                e = caught.exception
                self.assertIsInstance(e, hoikit.Error)
                self.assertEqual(e.exit_code, kind)
                self.assertEqual((e.file, e.line, e.field, e.hint),
                                 ("rig.yaml", 12, "cameras.left", "a hint"))
                self.assertEqual(e.message, "test error")
                self.assertIn("rig.yaml:12", str(e))
        self.assertTrue(issubclass(hoikit.UsageError, ValueError))


if __name__ == "__main__":
    unittest.main()
