"""Reads MANO's model pickles (MANO_RIGHT.pkl, MANO_LEFT.pkl) with numpy alone.

MANO's files were pickled by Python 2 with chumpy and scipy installed: most values are
numpy arrays, but `shapedirs` (and in some releases other arrays) is a chumpy `Ch`
object and `J_regressor` a scipy.sparse matrix. Neither library is needed to read
them: a pickle names each class by module and name and rebuilds an object by calling
the class (or `copyreg._reconstructor` / `object.__new__` on it) and handing it its
saved state. chumpy's `Ch.__getstate__` (chumpy/ch.py) saves the instance's __dict__
without the caches, so a plain `Ch` carries its value as the array `x`; a scipy sparse
matrix saves its __dict__: `data`, `indices`, `indptr` (CSC/CSR) or `row`, `col`
(COO), and `_shape` (older scipy: `shape`). This module stands in a small recording
class for every chumpy and scipy.sparse class and turns what they recorded into numpy
arrays. Any other class (a pickle that is not a MANO model, or an attempt to run code
through one) is refused by name.

Python 2's str objects (the arrays' raw bytes) are read with encoding="latin1", as
numpy documents for Python 2 pickles.
"""

import pickle

import numpy as np


class NotManoError(Exception):
    """The file is not a MANO model pickle (the message says why)."""


class _Recorded:
    """Stands in for a chumpy or scipy.sparse class: keeps what the pickle gives it."""

    module = ""
    name = ""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs, self.state = args, kwargs, None

    def __setstate__(self, state):
        self.state = state


def _recorded_class(module, name):
    return type(name, (_Recorded,), {"module": module, "name": name})


# Classes a MANO pickle needs besides chumpy's and scipy.sparse's.
_ALLOWED = {
    ("copy_reg", "_reconstructor"), ("copyreg", "_reconstructor"),
    ("__builtin__", "object"), ("builtins", "object"),
    ("__builtin__", "set"), ("builtins", "set"),
    ("numpy", "ndarray"), ("numpy", "dtype"),
    ("numpy.core.multiarray", "_reconstruct"), ("numpy.core.multiarray", "scalar"),
    ("numpy._core.multiarray", "_reconstruct"), ("numpy._core.multiarray", "scalar"),
}


class _ManoUnpickler(pickle.Unpickler):
    def find_class(self, module, name):
        if module.split(".")[0] in ("chumpy", "scipy"):
            return _recorded_class(module, name)
        if (module, name) in _ALLOWED:
            return super().find_class(module, name)
        raise NotManoError(f"it refers to {module}.{name}, which a MANO model does not hold")


def _state(obj):
    state = getattr(obj, "state", None)
    if isinstance(state, tuple) and len(state) == 2 and isinstance(state[1], dict):
        state = {**(state[0] or {}), **state[1]}  # (dict, slots)
    return state if isinstance(state, dict) else {}


def _sparse_to_dense(obj, key):
    s = _state(obj)
    shape = s.get("_shape", s.get("shape"))
    if shape is None:
        raise NotManoError(f"{key}: a {obj.module}.{obj.name} without a shape")
    dense = np.zeros(tuple(int(n) for n in shape), dtype=np.float64)
    data = np.asarray(s.get("data"), dtype=np.float64)
    kind = obj.name[:3]
    if kind in ("csc", "csr") and "indices" in s and "indptr" in s:
        indices, indptr = np.asarray(s["indices"]), np.asarray(s["indptr"])
        for outer in range(len(indptr) - 1):
            for k in range(indptr[outer], indptr[outer + 1]):
                if kind == "csc":
                    dense[indices[k], outer] += data[k]
                else:
                    dense[outer, indices[k]] += data[k]
    elif kind == "coo" and "row" in s and "col" in s:
        np.add.at(dense, (np.asarray(s["row"]), np.asarray(s["col"])), data)
    else:
        raise NotManoError(f"{key}: unsupported sparse matrix {obj.module}.{obj.name}")
    return dense


def _to_array(value, key):
    """A numpy array from a numpy array, a chumpy Ch or a scipy sparse matrix."""
    if isinstance(value, np.ndarray):
        return value
    if isinstance(value, _Recorded):
        if value.module.startswith("scipy"):
            return _sparse_to_dense(value, key)
        state = _state(value)
        if "x" in state:  # a plain chumpy Ch: its value
            return np.asarray(_to_array(state["x"], key))
        raise NotManoError(
            f"{key} is a chumpy {value.name} expression, not a plain array; save the "
            "model with plain arrays (smplx's tools/clean_ch.py does)")
    return np.asarray(value)


def load_mano_pickle(path):
    """The pickle's dictionary with every array-like value as a numpy array.

    Raises NotManoError when the file is not a pickled dictionary or refers to classes
    a MANO model does not contain; OSError when it cannot be read."""
    with open(path, "rb") as f:
        try:
            data = _ManoUnpickler(f, encoding="latin1").load()
        except NotManoError:
            raise
        except Exception as e:  # a truncated or non-pickle file
            raise NotManoError(f"not a readable pickle ({type(e).__name__}: {e})") from None
    if not isinstance(data, dict):
        raise NotManoError(f"the pickle holds a {type(data).__name__}, not a dictionary")
    out = {}
    for key, value in data.items():
        out[key] = value if isinstance(value, (str, bytes)) else _to_array(value, key)
    return out
