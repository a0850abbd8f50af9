"""The type stubs cover the module: every public name of hoikit._hoikit is declared in
_hoikit.pyi or the stub-only modules it re-exports, and every declared function or
class exists (a stub for something unbound would mislead a type checker)."""
import ast
import os
import unittest

import hoikit
from hoikit import _hoikit

STUBS = ["_hoikit.pyi", "_hoikit_measures.pyi", "_hoikit_worlds.pyi"]
ALIASES = {"ArrayLike", "Array"}  # typing helpers of the stubs, not module names


def declared_names():
    folder = os.path.dirname(hoikit.__file__)
    names = set()
    for stub in STUBS:
        with open(os.path.join(folder, stub)) as f:
            tree = ast.parse(f.read())
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                names.add(node.name)
            elif isinstance(node, ast.Assign):
                names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names - ALIASES


class StubsTest(unittest.TestCase):
    def test_stubs_and_module_name_the_same_things(self):
        declared = declared_names()
        bound = {n for n in dir(_hoikit) if not n.startswith("__")}
        self.assertEqual(sorted(bound - declared), [], "bound but not in the stubs")
        self.assertEqual(sorted(declared - bound), [], "in the stubs but not bound")


if __name__ == "__main__":
    unittest.main()
