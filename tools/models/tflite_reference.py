"""An independent numpy evaluation of a TFLite graph, by TFLite's own semantics (NHWC,
SAME/VALID padding as TFLite computes it, half-pixel bilinear resizing), in float64.

It shares only the flatbuffer reader with the converter: every operator is written here
from the TFLite definition, not from the ONNX one, so an agreement between this and the
converted ONNX model checks the conversion rather than repeating it.
"""

import numpy as np

import tflite_reader


def _same_pads(size, k, stride, dilation=1):
    out = -(-size // stride)
    total = max((out - 1) * stride + (k - 1) * dilation + 1 - size, 0)
    return total // 2, total - total // 2


def _pad_spatial(x, opts, kh, kw, value=0.0):
    if opts["padding"] == "VALID":
        return x
    top, bottom = _same_pads(x.shape[1], kh, opts["stride_h"])
    left, right = _same_pads(x.shape[2], kw, opts["stride_w"])
    return np.pad(x, ((0, 0), (top, bottom), (left, right), (0, 0)), constant_values=value)


def _windows(x, kh, kw, sh, sw):
    """Yields (i, j, view) for each kernel offset: view[n, y, x, c] = x[n, y*sh+i, x*sw+j, c]."""
    oh = (x.shape[1] - kh) // sh + 1
    ow = (x.shape[2] - kw) // sw + 1
    for i in range(kh):
        for j in range(kw):
            yield i, j, x[:, i:i + (oh - 1) * sh + 1:sh, j:j + (ow - 1) * sw + 1:sw, :]


def _activate(y, act):
    if act == 0:
        return y
    if act == 1:
        return np.maximum(y, 0.0)
    if act == 3:
        return np.clip(y, 0.0, 6.0)
    raise ValueError(f"fused activation {act} not supported")


def _conv(x, w, b, opts):
    assert opts["dilation_w"] == 1 and opts["dilation_h"] == 1
    _, kh, kw, _ = w.shape  # OHWI
    x = _pad_spatial(x, opts, kh, kw)
    y = 0.0
    for i, j, v in _windows(x, kh, kw, opts["stride_h"], opts["stride_w"]):
        y = y + v @ w[:, i, j, :].T
    return _activate(y + b, opts["act"])


def _depthwise(x, w, b, opts):
    assert opts["depth_multiplier"] == 1
    _, kh, kw, _ = w.shape  # 1HWC
    x = _pad_spatial(x, opts, kh, kw)
    y = 0.0
    for i, j, v in _windows(x, kh, kw, opts["stride_h"], opts["stride_w"]):
        y = y + v * w[0, i, j, :]
    return _activate(y + b, opts["act"])


def _max_pool(x, opts):
    kh, kw = opts["filter_h"], opts["filter_w"]
    x = _pad_spatial(x, opts, kh, kw, value=-np.inf)
    y = None
    for _, _, v in _windows(x, kh, kw, opts["stride_h"], opts["stride_w"]):
        y = v if y is None else np.maximum(y, v)
    return _activate(y, opts["act"])


def _resize_bilinear(x, size, opts):
    """TFLite RESIZE_BILINEAR; with half_pixel_centers the source coordinate of output
    pixel o is (o + 0.5) * in / out - 0.5, clamped to the image."""
    assert opts["half_pixel_centers"] and not opts["align_corners"]

    def axis(n_in, n_out):
        src = np.clip((np.arange(n_out) + 0.5) * n_in / n_out - 0.5, 0, n_in - 1)
        lo = np.floor(src).astype(int)
        hi = np.minimum(lo + 1, n_in - 1)
        return lo, hi, src - lo

    y0, y1, fy = axis(x.shape[1], int(size[0]))
    x0, x1, fx = axis(x.shape[2], int(size[1]))
    fy = fy[None, :, None, None]
    fx = fx[None, None, :, None]
    top = x[:, y0][:, :, x0] * (1 - fx) + x[:, y0][:, :, x1] * fx
    bottom = x[:, y1][:, :, x0] * (1 - fx) + x[:, y1][:, :, x1] * fx
    return top * (1 - fy) + bottom * fy


def evaluate(graph, inputs):
    """Runs `graph` (tflite_reader.Graph) on `inputs` (list of NHWC arrays, one per graph
    input); returns the list of graph outputs as float64 arrays."""
    consts, ops = tflite_reader.fold_dequantize(graph)
    values = {i: (c.astype(np.float64) if c.dtype == np.float32 else c) for i, c in consts.items()}
    for i, x in zip(graph.inputs, inputs):
        values[i] = np.asarray(x, np.float64)
    for op in ops:
        a = [values[i] if i >= 0 else None for i in op.inputs]
        o = op.options
        if op.op == "CONV_2D":
            y = _conv(a[0], a[1], a[2], o)
        elif op.op == "DEPTHWISE_CONV_2D":
            y = _depthwise(a[0], a[1], a[2], o)
        elif op.op == "ADD":
            y = _activate(a[0] + a[1], o["act"])
        elif op.op == "PRELU":
            y = np.where(a[0] >= 0, a[0], a[0] * a[1])
        elif op.op == "MAX_POOL_2D":
            y = _max_pool(a[0], o)
        elif op.op == "PAD":
            y = np.pad(a[0], a[1].astype(int))
        elif op.op == "RESIZE_BILINEAR":
            y = _resize_bilinear(a[0], a[1], o)
        elif op.op == "RESHAPE":
            y = a[0].reshape(a[1].tolist() if a[1] is not None else o["new_shape"])
        elif op.op == "CONCATENATION":
            y = _activate(np.concatenate(a, axis=o["axis"]), o["act"])
        elif op.op == "MEAN":
            y = a[0].mean(axis=tuple(a[1].tolist()), keepdims=o["keep_dims"])
        elif op.op == "FULLY_CONNECTED":
            assert o["weights_format"] == 0
            y = a[0].reshape(-1, a[1].shape[1]) @ a[1].T
            if len(a) > 2 and a[2] is not None:
                y = y + a[2]
            y = _activate(y, o["act"])
        elif op.op == "LOGISTIC":
            y = 1.0 / (1.0 + np.exp(-a[0]))
        else:
            raise ValueError(f"operator {op.op} not supported by the reference evaluator")
        expected = graph.tensors[op.outputs[0]].shape
        if tuple(y.shape) != tuple(expected):
            raise ValueError(f"{op.op}: shape {y.shape}, TFLite says {expected}")
        values[op.outputs[0]] = y
    return [values[i] for i in graph.outputs]
