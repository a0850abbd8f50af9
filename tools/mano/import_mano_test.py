"""Test of `hoikit hand-model import`: builds MANO-style pickles the way MANO's files
were made (Python 2, protocol 2, a chumpy Ch for shapedirs, a scipy CSC matrix for
J_regressor) from known arrays, without chumpy or scipy: both are faked here, with the
state chumpy's Ch.__getstate__ and scipy's sparse matrices pickle. Checks the .hkm
written against the arrays exactly, the left-hand shapedirs fix, and the errors.

  usage: import_mano_test.py HOIKIT WORK_DIR       (exit 77 = skipped: no numpy)
"""

import io
import json
import os
import pickle
import struct
import subprocess
import sys
import types

try:
    import numpy as np
except ImportError:
    print("skipped: numpy is missing")
    sys.exit(77)

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hkm  # noqa: E402


# --- Fake chumpy and scipy.sparse, registered under their real module names --------
def _module(name):
    module = types.ModuleType(name)
    sys.modules[name] = module
    return module


class Ch:
    """chumpy.ch.Ch as pickled: __getstate__ is __dict__ without _parents and _cache."""

    def __init__(self, x):
        self.__dict__.update({"_dirty_vars": set(), "_itr": None,
                              "_depends_on_deps": {}, "_make_dense": False,
                              "_make_sparse": False, "x": np.asarray(x, np.float64)})

    def __getstate__(self):
        return dict(self.__dict__)


class add(Ch):  # a chumpy expression (chumpy.ch_ops.add): no "x" of its own
    def __init__(self, a, b):
        self.__dict__.update({"a": a, "b": b, "_dirty_vars": set()})


class csc_matrix:
    """scipy.sparse.csc.csc_matrix as pickled: its __dict__."""

    def __init__(self, dense):
        dense = np.asarray(dense)
        data, indices, indptr = [], [], [0]
        for c in range(dense.shape[1]):
            for r in np.nonzero(dense[:, c])[0]:
                data.append(dense[r, c])
                indices.append(r)
            indptr.append(len(data))
        self.__dict__.update({"_shape": dense.shape, "maxprint": 50,
                              "data": np.asarray(data), "indices": np.asarray(indices, np.int32),
                              "indptr": np.asarray(indptr, np.int32)})


Ch.__module__ = "chumpy.ch"
add.__module__ = "chumpy.ch_ops"
csc_matrix.__module__ = "scipy.sparse.csc"
_module("chumpy")
_module("chumpy.ch").Ch = Ch
_module("chumpy.ch_ops").add = add
_module("scipy")
_module("scipy.sparse")
_module("scipy.sparse.csc").csc_matrix = csc_matrix


class Python2Pickler(pickle._Pickler):
    """Protocol 2 as Python 2 wrote it: bytes and ASCII str as Python 2 str
    (BINSTRING), which Python 3 reads back with encoding="latin1"."""

    dispatch = dict(pickle._Pickler.dispatch)

    def save_py2_str(self, obj):
        raw = obj if isinstance(obj, bytes) else obj.encode("latin1")
        if len(raw) < 256:
            self.write(pickle.SHORT_BINSTRING + struct.pack("<B", len(raw)) + raw)
        else:
            self.write(pickle.BINSTRING + struct.pack("<i", len(raw)) + raw)
        self.memoize(obj)

    dispatch[bytes] = save_py2_str
    dispatch[str] = save_py2_str


def python2_pickle(obj, path):
    buffer = io.BytesIO()
    Python2Pickler(buffer, protocol=2).dump(obj)
    with open(path, "wb") as f:
        f.write(buffer.getvalue())


# --- Known arrays with MANO's sizes -----------------------------------------------
def known_arrays(seed):
    rng = np.random.default_rng(seed)
    v = 778
    regressor = np.zeros((16, v))
    for j in range(16):
        ids = rng.choice(v, 24, replace=False)
        regressor[j, ids] = rng.random(24)
        regressor[j] /= regressor[j].sum()
    weights = rng.random((v, 16))
    weights /= weights.sum(axis=1, keepdims=True)
    return {
        "v_template": 0.05 * rng.standard_normal((v, 3)),
        "f": rng.integers(0, v, (1538, 3)).astype(np.uint32),
        "J_regressor": regressor,
        "weights": weights,
        "kintree_table": np.array([[4294967295, 0, 1, 2, 0, 4, 5, 0, 7, 8, 0, 10, 11, 0, 13, 14],
                                   list(range(16))], dtype=np.int64),
        "shapedirs": 0.01 * rng.standard_normal((v, 3, 10)),
        "posedirs": 0.01 * rng.standard_normal((v, 3, 135)),
        "hands_components": rng.standard_normal((45, 45)),
        "hands_mean": 0.3 * rng.standard_normal(45),
        "hands_coeffs": rng.standard_normal((1554, 45)),
        "J": 0.05 * rng.standard_normal((16, 3)),
        "bs_style": "lbs",
        "bs_type": "lrotmin",
    }


def mano_pickle(arrays):
    """The dictionary as MANO's files hold it: shapedirs a Ch, J_regressor CSC."""
    d = dict(arrays)
    d["shapedirs"] = Ch(arrays["shapedirs"])
    d["J_regressor"] = csc_matrix(arrays["J_regressor"])
    return d


failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def rotation(w):
    """Rodrigues: the rotation matrix of axis-angle w."""
    angle = np.linalg.norm(w)
    k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / angle
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def run(hoikit, *args):
    return subprocess.run([hoikit, "hand-model", "import", *args],
                          capture_output=True, text=True)


def main():
    hoikit, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    arrays = known_arrays(5)
    right_pkl = os.path.join(work, "MANO_RIGHT.pkl")
    python2_pickle(mano_pickle(arrays), right_pkl)
    with open(right_pkl, "rb") as f:
        raw = f.read()
    check(raw[:2] == b"\x80\x02" and b"chumpy.ch" in raw and b"scipy.sparse.csc" in raw,
          "the test pickle looks like MANO's (protocol 2, chumpy, scipy)")

    out = os.path.join(work, "right.hkm")
    result = run(hoikit, right_pkl, "--out", out, "--json")
    check(result.returncode == 0, f"import exits 0 ({result.returncode}: {result.stderr})")
    auto = json.loads(result.stdout) if result.returncode == 0 else {}
    # ... and --posedirs half rounds them.
    result = run(hoikit, right_pkl, "--out", out, "--json", "--posedirs", "half")
    check(result.returncode == 0, f"import exits 0 ({result.returncode}: {result.stderr})")
    if result.returncode == 0:
        model = hkm.read_hkm(out)
        for name, source in (("v_template", "v_template"), ("J_regressor", "J_regressor"),
                             ("weights", "weights"), ("shapedirs", "shapedirs"),
                             ("hands_components", "hands_components"),
                             ("hands_mean", "hands_mean")):
            check(np.array_equal(model[name], arrays[source]), f"{name} converted exactly")
        # posedirs: by default rounded to half precision with a power-of-two scale per
        # 16 vertices and feature (hand/pose_dirs_half.h), stored as float32.
        exact = arrays["posedirs"]
        stored = model["posedirs"].astype(np.float64)
        check(model["posedirs"].dtype == np.float32, "posedirs stored as float32")
        rows = exact.reshape(-1, 135)
        changes = (stored - exact).reshape(-1, 135)
        within = True
        for first in range(0, rows.shape[0], 48):
            group = np.abs(rows[first:first + 48])
            binade = 2.0 ** np.floor(np.log2(group.max(axis=0)))
            within &= bool((np.abs(changes[first:first + 48]) <= binade * 2.0**-11).all())
            # 11 significant bits at most: the value over its group's ulp is an integer.
            ulp = binade * 2.0**-14 * 2.0**-24  # half's subnormal spacing times the scale
            within &= bool((np.abs(stored.reshape(-1, 135)[first:first + 48] / ulp) % 1 == 0).all())
        check(within, "posedirs each within half an ulp of its group's half precision")
        # auto: half only when it moves no vertex by more than 10 um; these 1 cm dense
        # random blend shapes (far larger than a hand model's) stay float32 ...
        check(auto.get("posedirs") == "float32", "auto keeps float32 for these")
        summary = json.loads(result.stdout)
        check(summary.get("posedirs") == "half", "--posedirs half says so")
        # The summary's bound holds for a pose with every feature at its extreme, +-2,
        # and for many random poses (features of random rotations).
        bound = summary.get("posedirs_rounding_bound_m", 0.0)
        feature = 2.0 * np.sign(stored - exact)  # worst signs
        worst = np.linalg.norm(np.einsum("vkp,vkp->vk", stored - exact, feature), axis=1).max()
        rng = np.random.default_rng(8)
        random_worst = 0.0
        for _ in range(200):
            features = np.concatenate([(rotation(rng.uniform(-1, 1, 3)) - np.eye(3)).ravel()
                                       for _ in range(15)])
            moved = np.einsum("vkp,p->vk", stored - exact, features)
            random_worst = max(random_worst, float(np.linalg.norm(moved, axis=1).max()))
        print(f"half posedirs (1 cm random blend shapes): bound {bound:.3g} m, worst pose "
              f"{worst:.3g} m, 200 random poses {random_worst:.3g} m")
        check(0.0 < random_worst <= worst <= bound < 2e-3,
              f"posedirs rounding bound {bound:.3g} m >= {worst:.3g} m for the worst pose")
        # --posedirs float32: rounded once to float32, to nearest.
        out32 = os.path.join(work, "right32.hkm")
        result32 = run(hoikit, right_pkl, "--out", out32, "--json", "--posedirs", "float32")
        check(result32.returncode == 0, f"float32 import exits 0 ({result32.stderr})")
        if result32.returncode == 0:
            model32 = hkm.read_hkm(out32)
            check(np.array_equal(model32["posedirs"], exact.astype(np.float32)),
                  "--posedirs float32 rounds to float32")
            bound32 = json.loads(result32.stdout).get("posedirs_rounding_bound_m", 1.0)
            check(0.0 < bound32 < 1e-6, f"float32 bound {bound32:.3g} m")
        check(np.array_equal(model["faces"], arrays["f"].astype(np.int32)), "faces exactly")
        check(model["parents"].tolist() == [-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 0, 10, 11, 0, 13, 14],
              "parents from kintree_table, root -1")
        check(model["tip_vertices"].tolist() == [744, 320, 443, 554, 671], "smplx tips")
        check(model["flags"] == hkm.FLAG_MANO, f"flags MANO, right ({model['flags']})")

    # The left hand: shapedirs' x negated (vchoutas/smplx#48), unless asked not to.
    left_pkl = os.path.join(work, "MANO_LEFT.pkl")
    python2_pickle(mano_pickle(arrays), left_pkl)
    left = os.path.join(work, "left.hkm")
    result = run(hoikit, left_pkl, "--out", left, "--tips", "manotorch", "--json")
    check(result.returncode == 0, f"left import exits 0 ({result.stderr})")
    check("x components equal MANO_RIGHT" in result.stdout,
          f"compared with MANO_RIGHT.pkl beside it ({result.stdout})")
    if result.returncode == 0:
        model = hkm.read_hkm(left)
        fixed = arrays["shapedirs"].copy()
        fixed[:, 0, :] *= -1.0
        check(np.array_equal(model["shapedirs"], fixed), "left shapedirs x negated")
        check(model["flags"] == hkm.FLAG_MANO | hkm.FLAG_LEFT | hkm.FLAG_LEFT_SHAPEDIRS_FIXED,
              f"left flags ({model['flags']})")
        check(model["tip_vertices"].tolist() == [745, 317, 445, 556, 673], "manotorch left tips")
    result = run(hoikit, left_pkl, "--out", left, "--keep-left-shapedirs")
    if result.returncode == 0:
        check(np.array_equal(hkm.read_hkm(left)["shapedirs"], arrays["shapedirs"]),
              "--keep-left-shapedirs keeps them")

    # A left file someone already fixed, beside its right one: left alone.
    fixed_dir = os.path.join(work, "fixed")
    os.makedirs(fixed_dir, exist_ok=True)
    python2_pickle(mano_pickle(arrays), os.path.join(fixed_dir, "MANO_RIGHT.pkl"))
    mirrored = dict(arrays)
    mirrored["shapedirs"] = arrays["shapedirs"].copy()
    mirrored["shapedirs"][:, 0, :] *= -1.0
    python2_pickle(mano_pickle(mirrored), os.path.join(fixed_dir, "MANO_LEFT.pkl"))
    result = run(hoikit, os.path.join(fixed_dir, "MANO_LEFT.pkl"), "--out", left, "--json")
    check(result.returncode == 0 and "already mirrored against MANO_RIGHT" in result.stdout,
          f"a fixed left beside its right is recognised ({result.stdout} {result.stderr})")
    if result.returncode == 0:
        model = hkm.read_hkm(left)
        check(np.array_equal(model["shapedirs"], mirrored["shapedirs"]), "and kept as it is")
        check(model["flags"] == hkm.FLAG_MANO | hkm.FLAG_LEFT, "not flagged as fixed")

    # Bad input: each a clear error naming the file, exit 3.
    def expect_bad(name, obj, text, extra=()):
        path = os.path.join(work, name)
        if isinstance(obj, bytes):
            with open(path, "wb") as f:
                f.write(obj)
        else:
            python2_pickle(obj, path)
        result = run(hoikit, path, "--out", os.path.join(work, "bad.hkm"), *extra)
        line = result.stderr.strip()
        check(result.returncode == 3 and path in line and text in line,
              f"{name}: exit 3 naming the file and '{text}' ({result.returncode}: {line})")
        check(not os.path.exists(os.path.join(work, "bad.hkm")), f"{name}: nothing written")

    smpl_like = {k: v for k, v in mano_pickle(arrays).items()
                 if k not in ("hands_components", "hands_mean")}
    expect_bad("SMPL_RIGHT.pkl", smpl_like, "not a MANO model: it has no hands_components")
    wrong = mano_pickle(arrays)
    wrong["posedirs"] = arrays["posedirs"][:, :, :130]
    expect_bad("wrong_RIGHT.pkl", wrong, "posedirs is 778 x 3 x 130, expected 778 x 3 x 135")
    expression = mano_pickle(arrays)
    expression["shapedirs"] = add(Ch(arrays["shapedirs"]), Ch(arrays["shapedirs"]))
    expect_bad("expr_RIGHT.pkl", expression, "shapedirs is a chumpy add expression")
    expect_bad("text_RIGHT.pkl", b"hello, not a pickle\n", "not a readable pickle")
    # A pickle that would run a command when loaded by pickle.load is refused by name.
    evil = b"\x80\x02cposix\nsystem\nq\x00X\x04\x00\x00\x00trueq\x01\x85q\x02Rq\x03."
    expect_bad("evil_RIGHT.pkl", evil, "refers to posix.system")

    missing = os.path.join(work, "nowhere", "MANO_RIGHT.pkl")
    result = run(hoikit, missing, "--out", os.path.join(work, "x.hkm"))
    check(result.returncode == 3 and missing in result.stderr,
          f"a missing pickle: exit 3 naming it ({result.returncode}: {result.stderr})")

    # No side in the name: a usage error (2) asking for --side.
    plain = os.path.join(work, "model.pkl")
    python2_pickle(mano_pickle(arrays), plain)
    result = run(hoikit, plain, "--out", os.path.join(work, "x.hkm"))
    check(result.returncode == 2 and "--side" in result.stderr,
          f"no side: exit 2 asking for --side ({result.returncode}: {result.stderr})")
    result = run(hoikit, plain, "--out", os.path.join(work, "x.hkm"), "--side", "left",
                 "--python", "/nonexistent/python3")
    check(result.returncode == 4 and "/nonexistent/python3" in result.stderr,
          f"missing python: exit 4 naming it ({result.returncode}: {result.stderr})")

    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("hand-model import: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
