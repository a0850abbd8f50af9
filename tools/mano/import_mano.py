"""Converts a MANO model pickle (MANO_RIGHT.pkl / MANO_LEFT.pkl, MANO v1.2 from
mano.is.tue.mpg.de) into hoikit's hand mesh model file (.hkm), with numpy only.

  usage: import_mano.py MODEL.pkl OUT.hkm --side right|left [--right MANO_RIGHT.pkl]
                        [--keep-left-shapedirs] [--tips smplx|manotorch|I,I,I,I,I]
                        [--posedirs auto|half|float32]

`hoikit hand-model import` runs this with Debian's /usr/bin/python3, then reads OUT.hkm
back with hoikit's own reader (which checks everything again) and writes the final
file. What is converted (MANO's key -> .hkm array):
  v_template, weights, shapedirs, hands_components, hands_mean: as they are; posedirs
  rounded to half precision with a power-of-two scale per block of 16 vertices and pose
  feature (--posedirs half: src/hoikit/hand/pose_dirs_half.h, what makes the forward
  pass fast), or to float32 (--posedirs float32, as smplx and manotorch hold them), or
  (auto, the default) half when that moves no vertex by more than 10 um for any pose,
  else float32; stored as float32 values either way; the summary's posedirs_rounding_bound_m,
  2 sum_p |stored - exact| per coordinate (|R - I| <= 2), the norm over a vertex's 3
  coordinates, the largest over vertices, bounds how far that moves any vertex for any
  pose;
  f -> faces; J_regressor (scipy sparse) -> dense; kintree_table[0] -> parents (the
  root's 2^32 - 1 becomes -1); --tips -> tip_vertices.
  J, bs_style ("lbs"), bs_type ("lrotmin"), hands_coeffs are not needed and are left out.
Left hands: MANO_LEFT's shapedirs are MANO_RIGHT's with the x components not mirrored
(vchoutas/smplx#48), so a beta shapes the two hands differently. As InterHand2.6M's code
and DexYCB's maintainers do, the importer negates shapedirs[:, 0, :] (the x component
of every direction) of a left model (flag bit 2 in the file) unless
--keep-left-shapedirs. With --right (the same release's MANO_RIGHT.pkl), it does so only
when the check InterHand2.6M's code makes finds the bug, sum |left x - right x| < 1
(a left file someone already fixed is left alone).

Exit codes: 0 done (a JSON summary on stdout), 3 not a MANO model or wrong sizes,
4 a file cannot be read or written, 10 numpy is missing. Errors are one line on
stderr, naming the file.
"""

import argparse
import json
import os
import sys

try:
    import numpy as np
except ImportError:
    sys.stderr.write("numpy is missing: install Debian's python3-numpy "
                     "(apt-get install python3-numpy, as scripts/setup.sh does)\n")
    sys.exit(10)

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hkm  # noqa: E402
import mano_pickle  # noqa: E402

SMPLX_TIPS = [744, 320, 443, 554, 671]  # smplx vertex_ids["mano"], HaMeR
MANOTORCH_TIPS = {"right": [745, 317, 444, 556, 673], "left": [745, 317, 445, 556, 673]}
REQUIRED = ["v_template", "f", "J_regressor", "weights", "kintree_table", "shapedirs",
            "posedirs", "hands_components", "hands_mean"]
MANO_PARENTS = [-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 0, 10, 11, 0, 13, 14]


class BadModel(Exception):
    pass


def tip_vertices(spec, side):
    if spec == "smplx":
        return SMPLX_TIPS
    if spec == "manotorch":
        return MANOTORCH_TIPS[side]
    try:
        ids = [int(x) for x in spec.split(",")]
    except ValueError:
        ids = []
    if len(ids) != 5:
        raise BadModel(f"--tips {spec}: give smplx, manotorch or five vertex ids")
    return ids


def expect_shape(name, array, shape):
    if array.ndim != len(shape) or any(w is not None and w != n
                                       for w, n in zip(shape, array.shape)):
        want = " x ".join("?" if w is None else str(w) for w in shape)
        got = " x ".join(str(n) for n in array.shape)
        raise BadModel(f"{name} is {got}, expected {want}")


def left_fix(side, keep_left_shapedirs, shapedirs, right_path):
    """(negate?, why) for the x components of a left model's shapedirs."""
    if side != "left":
        return False, "a right hand"
    if keep_left_shapedirs:
        return False, "kept as released (--keep-left-shapedirs)"
    if right_path is None:
        return True, "MANO_LEFT as released (no MANO_RIGHT to compare with)"
    try:
        right = np.asarray(mano_pickle.load_mano_pickle(right_path).get("shapedirs"),
                           dtype=np.float64)
    except mano_pickle.NotManoError as e:
        raise BadModel(f"--right {right_path}: {e}") from None
    if right.shape != shapedirs.shape:
        raise BadModel(f"--right {right_path}: its shapedirs are {right.shape}, "
                       f"the left's {shapedirs.shape}")
    difference = float(np.abs(shapedirs[:, 0, :] - right[:, 0, :]).sum())
    if difference < 1.0:
        return True, f"x components equal MANO_RIGHT's (sum |difference| {difference:.3g})"
    return False, f"already mirrored against MANO_RIGHT (sum |difference| {difference:.3g})"


# --posedirs auto: half precision when it moves no vertex by more than this for any
# pose (metres): the 0.01 mm to which hoikit prints mesh errors.
AUTO_HALF_BOUND_M = 1e-5


def rounding_bound(stored, exact):
    """The largest movement of a vertex by stored instead of exact posedirs, any pose."""
    per_coordinate = 2.0 * np.abs(stored - exact).sum(axis=2)
    return float(np.sqrt((per_coordinate**2).sum(axis=1)).max())


def round_posedirs_to_half(posedirs):
    """posedirs (V, 3, 135) rounded as hand/pose_dirs_half.h: per 48 rows (16 vertices x
    3 coordinates, rows 3 v + k) and feature, the scale 2^(e - 14) for the largest
    magnitude in [2^e, 2^(e+1)), each value the scale times an IEEE half (to nearest,
    ties to even). Exactly representable as float32; returned as float64."""
    v = posedirs.shape[0]
    rows = posedirs.reshape(3 * v, -1)
    blocks = -(-rows.shape[0] // 48)
    padded = np.zeros((blocks * 48, rows.shape[1]))
    padded[:rows.shape[0]] = rows
    groups = padded.reshape(blocks, 48, -1)
    largest = np.abs(groups).max(axis=1, keepdims=True)
    _, exponent = np.frexp(largest)  # largest = m 2^exponent, m in [0.5, 1)
    scale = np.where(largest > 0, np.ldexp(1.0, exponent - 1 - 14), 1.0)
    rounded = (groups / scale).astype(np.float16).astype(np.float64) * scale
    return rounded.reshape(-1, rows.shape[1])[:rows.shape[0]].reshape(posedirs.shape)


def convert(model, side, keep_left_shapedirs, tips, right_path=None):
    missing = [k for k in REQUIRED if k not in model]
    if missing:
        raise BadModel("not a MANO model: it has no " + ", ".join(missing) +
                       f" (keys: {', '.join(sorted(model))})")
    v_template = np.asarray(model["v_template"], dtype=np.float64)
    expect_shape("v_template", v_template, (None, 3))
    n = v_template.shape[0]
    arrays = {"v_template": v_template}
    arrays["faces"] = np.asarray(model["f"]).astype(np.int64)
    expect_shape("f", arrays["faces"], (None, 3))
    for key, shape in (("J_regressor", (16, n)), ("weights", (n, 16)),
                       ("shapedirs", (n, 3, None)), ("posedirs", (n, 3, 135)),
                       ("hands_components", (None, 45)), ("hands_mean", (45,))):
        arrays[key] = np.asarray(model[key], dtype=np.float64)
        expect_shape(key, arrays[key], shape)
    kintree = np.asarray(model["kintree_table"]).astype(np.int64)
    expect_shape("kintree_table", kintree, (2, 16))
    parents = kintree[0].copy()
    parents[parents >= 2**31] = -1
    if list(parents) != MANO_PARENTS or list(kintree[1]) != list(range(16)):
        raise BadModel(f"kintree_table is not MANO's 16-joint tree: {kintree.tolist()}")
    arrays["parents"] = parents
    arrays["tip_vertices"] = np.asarray(tip_vertices(tips, side), dtype=np.int64)
    for name in ("faces", "tip_vertices"):
        if arrays[name].min() < 0 or arrays[name].max() >= n:
            raise BadModel(f"{name} has a vertex id outside [0, {n})")
    for name, value in arrays.items():
        if not np.all(np.isfinite(value)):
            raise BadModel(f"{name} has a value that is not finite")
    fixed, why = left_fix(side, keep_left_shapedirs, arrays["shapedirs"], right_path)
    if fixed:
        arrays["shapedirs"] = arrays["shapedirs"].copy()
        arrays["shapedirs"][:, 0, :] *= -1.0
    flags = hkm.FLAG_MANO | (hkm.FLAG_LEFT if side == "left" else 0) | (
        hkm.FLAG_LEFT_SHAPEDIRS_FIXED if fixed else 0)
    left_out = sorted(k for k in model if k not in REQUIRED)
    return arrays, flags, (fixed, why), left_out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("out")
    parser.add_argument("--side", choices=["right", "left"], required=True)
    parser.add_argument("--keep-left-shapedirs", action="store_true")
    parser.add_argument("--right", help="MANO_RIGHT.pkl of the same release (left only)")
    parser.add_argument("--tips", default="smplx")
    parser.add_argument("--posedirs", choices=["auto", "half", "float32"], default="auto")
    args = parser.parse_args()
    try:
        model = mano_pickle.load_mano_pickle(args.model)
        arrays, flags, (fixed, why), left_out = convert(
            model, args.side, args.keep_left_shapedirs, args.tips, args.right)
    except OSError as e:
        sys.stderr.write(f"{e.filename or args.model}: cannot read the file: {e.strerror}\n")
        return 4
    except (mano_pickle.NotManoError, BadModel) as e:
        sys.stderr.write(f"{args.model}: {e}\n")
        return 3
    description = (f"{os.path.basename(args.model)}: MANO model ({args.side} hand) "
                   "imported by hoikit hand-model import; MANO's licence applies "
                   "(mano.is.tue.mpg.de)")
    exact = arrays["posedirs"]
    half = round_posedirs_to_half(exact)
    precision = args.posedirs
    if precision == "auto":
        precision = "half" if rounding_bound(half, exact) <= AUTO_HALF_BOUND_M else "float32"
    arrays["posedirs"] = (half if precision == "half"
                          else exact.astype(np.float32).astype(np.float64))
    try:
        hkm.write_hkm(args.out, arrays, flags, description)
    except OSError as e:
        sys.stderr.write(f"{args.out}: cannot write the file: {e.strerror}\n")
        return 4
    # Each coordinate's pose offset changes by at most sum_p |stored - exact| |f_p| <=
    # 2 sum_p |stored - exact|; the vertex by the norm over its 3 coordinates, and
    # skinning (a blend of rotations, norm <= 1) does not enlarge it.
    bound = rounding_bound(arrays["posedirs"], exact)
    print(json.dumps({"vertices": int(arrays["v_template"].shape[0]),
                      "posedirs": precision,
                      "posedirs_rounding_bound_m": bound,
                      "faces": int(arrays["faces"].shape[0]),
                      "shape": int(arrays["shapedirs"].shape[2]),
                      "pca_components": int(arrays["hands_components"].shape[0]),
                      "side": args.side, "left_shapedirs_fixed": fixed,
                      "left_shapedirs_reason": why,
                      "left_out": left_out}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
