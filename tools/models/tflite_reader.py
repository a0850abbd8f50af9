"""Reads a TFLite flatbuffer into plain Python objects.

The field slots follow the published TFLite schema (tensorflow/lite/schema/schema.fbs):
slot = 4 + 2 * field index, a union taking two slots (type, value). Only what the
MediaPipe hand models use is decoded; an operator this reader does not know is kept
with its code so that the converter and the reference evaluator can refuse it by name.
Weights stored as float16 are returned as float16 numpy arrays; DEQUANTIZE ops are left
in the graph for the consumers to fold.
"""

import dataclasses

import flatbuffers
import numpy as np
from flatbuffers import number_types as N

# BuiltinOperator codes (schema.fbs enum BuiltinOperator).
OPS = {
    0: "ADD", 2: "CONCATENATION", 3: "CONV_2D", 4: "DEPTHWISE_CONV_2D",
    6: "DEQUANTIZE", 9: "FULLY_CONNECTED", 14: "LOGISTIC", 17: "MAX_POOL_2D",
    19: "RELU", 21: "RELU6", 22: "RESHAPE", 23: "RESIZE_BILINEAR", 34: "PAD",
    40: "MEAN", 54: "PRELU",
}
# TensorType (schema.fbs enum TensorType).
DTYPES = {0: np.float32, 1: np.float16, 2: np.int32, 3: np.uint8, 4: np.int64}
# ActivationFunctionType.
ACTIVATIONS = {0: None, 1: "RELU", 3: "RELU6"}


class _Table:
    """A flatbuffer table with typed accessors by field index."""

    def __init__(self, buf, pos):
        self.t = flatbuffers.table.Table(buf, pos)

    def _off(self, field):
        return self.t.Offset(4 + 2 * field)

    def scalar(self, field, flags, default):
        o = self._off(field)
        return self.t.Get(flags, o + self.t.Pos) if o else default

    def string(self, field):
        o = self._off(field)
        return self.t.String(o + self.t.Pos).decode() if o else ""

    def vector(self, field, dtype):
        o = self._off(field)
        if not o:
            return np.zeros(0, dtype)
        start = self.t.Vector(o)
        n = self.t.VectorLen(o)
        return np.frombuffer(self.t.Bytes, dtype, n, start).copy()

    def tables(self, field):
        o = self._off(field)
        if not o:
            return []
        start = self.t.Vector(o)
        return [_Table(self.t.Bytes, self.t.Indirect(start + 4 * i))
                for i in range(self.t.VectorLen(o))]

    def table(self, field):
        o = self._off(field)
        return _Table(self.t.Bytes, self.t.Indirect(o + self.t.Pos)) if o else None


@dataclasses.dataclass
class Tensor:
    name: str
    shape: tuple
    dtype: type
    data: np.ndarray | None  # constant contents, None for activations


@dataclasses.dataclass
class Operator:
    op: str                 # OPS name, or "UNKNOWN_<code>"
    inputs: list            # tensor indices (-1 = absent optional input)
    outputs: list
    options: dict


@dataclasses.dataclass
class Graph:
    tensors: list
    operators: list
    inputs: list
    outputs: list


def _options(op, t):
    """Decodes the builtin options table `t` of operator `op` into a dict."""
    if t is None:
        return {}
    i8, i32, b = N.Int8Flags, N.Int32Flags, N.BoolFlags
    pad = lambda v: "SAME" if v == 0 else "VALID"
    if op == "CONV_2D":
        return dict(padding=pad(t.scalar(0, i8, 0)), stride_w=t.scalar(1, i32, 0),
                    stride_h=t.scalar(2, i32, 0), act=t.scalar(3, i8, 0),
                    dilation_w=t.scalar(4, i32, 1), dilation_h=t.scalar(5, i32, 1))
    if op == "DEPTHWISE_CONV_2D":
        return dict(padding=pad(t.scalar(0, i8, 0)), stride_w=t.scalar(1, i32, 0),
                    stride_h=t.scalar(2, i32, 0), depth_multiplier=t.scalar(3, i32, 0),
                    act=t.scalar(4, i8, 0), dilation_w=t.scalar(5, i32, 1),
                    dilation_h=t.scalar(6, i32, 1))
    if op == "MAX_POOL_2D":
        return dict(padding=pad(t.scalar(0, i8, 0)), stride_w=t.scalar(1, i32, 0),
                    stride_h=t.scalar(2, i32, 0), filter_w=t.scalar(3, i32, 0),
                    filter_h=t.scalar(4, i32, 0), act=t.scalar(5, i8, 0))
    if op == "FULLY_CONNECTED":
        return dict(act=t.scalar(0, i8, 0), weights_format=t.scalar(1, i8, 0),
                    keep_num_dims=t.scalar(2, b, False))
    if op == "CONCATENATION":
        return dict(axis=t.scalar(0, i32, 0), act=t.scalar(1, i8, 0))
    if op == "ADD":
        return dict(act=t.scalar(0, i8, 0))
    if op == "RESHAPE":
        return dict(new_shape=t.vector(0, np.int32).tolist())
    if op == "RESIZE_BILINEAR":
        return dict(align_corners=t.scalar(2, b, False),
                    half_pixel_centers=t.scalar(3, b, False))
    if op == "MEAN":
        return dict(keep_dims=t.scalar(0, b, False))
    return {}


def read(path):
    """Reads subgraph 0 of the TFLite model at `path`."""
    buf = bytearray(open(path, "rb").read())
    root = flatbuffers.util.GetBufferIdentifier(buf, 0, True)
    if bytes(buf[4:8]) != b"TFL3":
        raise ValueError(f"{path}: not a TFLite flatbuffer (identifier {bytes(root)!r})")
    model = _Table(buf, flatbuffers.encode.Get(N.UOffsetTFlags.packer_type, buf, 0))
    codes = []
    for oc in model.tables(1):
        code = oc.scalar(3, N.Int32Flags, 0)
        code = max(code, oc.scalar(0, N.Int8Flags, 0))  # deprecated_builtin_code
        codes.append(code)
    buffers = [b.vector(0, np.uint8) for b in model.tables(4)]
    subgraphs = model.tables(2)
    if len(subgraphs) != 1:
        raise ValueError(f"{path}: expected 1 subgraph, found {len(subgraphs)}")
    sg = subgraphs[0]
    tensors = []
    for t in sg.tables(0):
        shape = tuple(int(s) for s in t.vector(0, np.int32))
        ttype = t.scalar(1, N.Int8Flags, 0)
        if ttype not in DTYPES:
            raise ValueError(f"{path}: tensor type {ttype} not supported")
        dtype = DTYPES[ttype]
        raw = buffers[t.scalar(2, N.Uint32Flags, 0)]
        data = None
        if raw.size:
            data = np.frombuffer(raw.tobytes(), dtype).reshape(shape)
        tensors.append(Tensor(t.string(3), shape, dtype, data))
    operators = []
    for o in sg.tables(3):
        code = codes[o.scalar(0, N.Uint32Flags, 0)]
        op = OPS.get(code, f"UNKNOWN_{code}")
        operators.append(Operator(op, o.vector(1, np.int32).tolist(),
                                  o.vector(2, np.int32).tolist(),
                                  _options(op, o.table(4))))
    return Graph(tensors, operators, sg.vector(1, np.int32).tolist(),
                 sg.vector(2, np.int32).tolist())


def fold_dequantize(graph):
    """Returns {tensor index: float32 constant} for every constant, DEQUANTIZE outputs
    included, and the operators that remain once DEQUANTIZE ops are folded away."""
    consts = {i: t.data.astype(np.float32) if t.dtype in (np.float16, np.float32) else t.data
              for i, t in enumerate(graph.tensors) if t.data is not None}
    rest = []
    for op in graph.operators:
        if op.op == "DEQUANTIZE":
            src = graph.tensors[op.inputs[0]]
            if src.data is None or src.dtype != np.float16:
                raise ValueError(f"DEQUANTIZE of non-constant or non-float16 '{src.name}'")
            consts[op.outputs[0]] = src.data.astype(np.float32)
        else:
            rest.append(op)
    return consts, rest
