"""hoikit's hand mesh model file (.hkm) with numpy: read_hkm and write_hkm.

The format is described in src/hoikit/io/hands/hand_mesh_file.h and docs/formats.md
("Hand mesh models"): little-endian, b"HOIKITHM", uint32 version (1), uint32 flags,
uint32 number of arrays, uint32 description length, the description (UTF-8), then per
array: uint8 name length, the name, uint8 type (1 float64, 2 int32, 3 float32), uint8
number of dimensions, uint32 dimensions, the values in C order. posedirs are float32
(as smplx and manotorch hold them); a float64 posedirs (files written before) is read
rounded to float32, as hoikit's reader does, so both readers see the same model.
"""

import struct

import numpy as np

MAGIC = b"HOIKITHM"
VERSION = 1
FLAG_LEFT, FLAG_MANO, FLAG_LEFT_SHAPEDIRS_FIXED = 1, 2, 4

# Name -> numpy type, in the order hoikit writes them.
ARRAYS = {
    "v_template": "<f8",
    "faces": "<i4",
    "J_regressor": "<f8",
    "weights": "<f8",
    "parents": "<i4",
    "shapedirs": "<f8",
    "posedirs": "<f4",
    "hands_components": "<f8",
    "hands_mean": "<f8",
    "tip_vertices": "<i4",
}
_TYPE_CODE = {"<f8": 1, "<i4": 2, "<f4": 3}
_DTYPE = {code: dtype for dtype, code in _TYPE_CODE.items()}


class HkmError(Exception):
    pass


def read_hkm(path):
    """Returns {"flags": int, "description": str, name: array for every array}."""
    with open(path, "rb") as f:
        data = f.read()
    pos = 0

    def take(n, what):
        nonlocal pos
        if pos + n > len(data):
            raise HkmError(f"{path}: the file ends inside {what}")
        part = data[pos:pos + n]
        pos += n
        return part

    if take(8, "the magic") != MAGIC:
        raise HkmError(f"{path}: not a hoikit hand mesh model")
    version, flags, count, description_size = struct.unpack("<4I", take(16, "the header"))
    if version != VERSION:
        raise HkmError(f"{path}: version {version} is not supported")
    model = {"flags": flags,
             "description": take(description_size, "the description").decode("utf-8")}
    for _ in range(count):
        (name_size,) = struct.unpack("<B", take(1, "a name"))
        name = take(name_size, "a name").decode("ascii")
        type_code, ndim = struct.unpack("<BB", take(2, name))
        dims = struct.unpack(f"<{ndim}I", take(4 * ndim, name))
        if type_code not in _DTYPE:
            raise HkmError(f"{path}: {name} has unknown type {type_code}")
        dtype = _DTYPE[type_code]
        size = int(np.prod(dims, dtype=np.int64)) * np.dtype(dtype).itemsize
        model[name] = np.frombuffer(take(size, name), dtype=dtype).reshape(dims).copy()
    if pos != len(data):
        raise HkmError(f"{path}: trailing bytes")
    if "posedirs" in model:
        model["posedirs"] = model["posedirs"].astype("<f4")
    missing = [n for n in ARRAYS if n not in model]
    if missing:
        raise HkmError(f"{path}: missing {', '.join(missing)}")
    return model


def encode_hkm(arrays, flags, description):
    """The bytes of a .hkm file holding `arrays` (name -> array, every name of ARRAYS)."""
    text = description.encode("utf-8")
    out = [MAGIC, struct.pack("<4I", VERSION, flags, len(ARRAYS), len(text)), text]
    for name, dtype in ARRAYS.items():
        value = np.ascontiguousarray(arrays[name], dtype=dtype)
        out.append(struct.pack("<B", len(name)) + name.encode("ascii"))
        out.append(struct.pack("<BB", _TYPE_CODE[dtype], value.ndim))
        out.append(struct.pack(f"<{value.ndim}I", *value.shape))
        out.append(value.tobytes())
    return b"".join(out)


def write_hkm(path, arrays, flags, description):
    with open(path, "wb") as f:
        f.write(encode_hkm(arrays, flags, description))
