"""Converts a MediaPipe TFLite model (hands, Objectron's detector and box models) (NHWC, float16 weights) into an ONNX model that
OpenCV 4.6's DNN module reads: NCHW, float32 initialisers, explicit asymmetric SAME
padding, and the operator forms that OpenCV 4.6 parses.

  usage: tflite_to_onnx.py IN.tflite OUT.onnx

The ONNX input is NCHW float32 [1, 3, H, W] (as cv::dnn::blobFromImage makes it). The
outputs keep TFLite's shapes and get names (see OUTPUT_NAMES).

OpenCV 4.6 constraints this works around (each checked by the C++ conversion test):
- float16 initialisers are rejected: weights are written as float32.
- Clip is parsed only with min/max as attributes (opset < 11): a model with RELU6 is
  written at opset 10. Resize is parsed with half-pixel coordinates only at opset 11: a
  model with RESIZE_BILINEAR is written at opset 11 (no model has both).
- RESHAPE of an NHWC tensor relies on NHWC element order: the tensor is transposed back
  to NHWC before reshaping. A RESHAPE whose result is 4-D (the SSD detector's
  [1, N, 1, 4] box encodings) gives a tensor in TFLite's own element order ("plain"):
  it is concatenated and reshaped as it is, never transposed.
"""

import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

import tflite_reader

# Output names by model kind, in TFLite output order (MediaPipe's hand_landmark,
# palm_detection, Objectron's SSD detector and 3D box graphs split the output tensors in
# this order).
OUTPUT_NAMES = {
    "landmark": ["landmarks", "presence", "handedness", "world_landmarks"],
    "palm": ["regressors", "scores"],
    "ssd": ["box_encodings", "class_logits"],
    "box": ["keypoints", "presence"],
}


def model_kind(graph):
    """The OUTPUT_NAMES key of `graph`, told apart by its output shapes."""
    shapes = [graph.tensors[i].shape for i in graph.outputs]
    if len(shapes) == 4:
        return "landmark"
    if len(shapes) == 2 and len(shapes[0]) == 3 and shapes[0][2] == 18:
        return "palm"
    if len(shapes) == 2 and len(shapes[0]) == 3 and shapes[0][2] == 4:
        return "ssd"
    if len(shapes) == 2 and shapes[0] == (1, 18) and shapes[1] == (1, 1):
        return "box"
    raise ValueError(f"no known model has outputs of shapes {shapes}")


class _Builder:
    def __init__(self, graph):
        self.g = graph
        self.consts, self.ops = tflite_reader.fold_dequantize(graph)
        self.nodes, self.inits = [], []
        self.names = {}   # tensor index -> ONNX value name
        self.plain = set()  # 4-D tensors in TFLite's element order (not NCHW)
        self.count = 0

    def fresh(self, stem):
        self.count += 1
        return f"{stem}_{self.count}"

    def init(self, array, stem):
        name = self.fresh(stem)
        array = np.ascontiguousarray(array)
        if array.dtype == np.float64 or array.dtype == np.float16:
            array = array.astype(np.float32)
        self.inits.append(numpy_helper.from_array(array, name))
        return name

    def node(self, op, inputs, outputs, **attrs):
        self.nodes.append(helper.make_node(op, inputs, outputs, name=self.fresh(op), **attrs))

    def value(self, i):
        return self.names[i]

    def out(self, op):
        i = op.outputs[0]
        self.names[i] = self.g.tensors[i].name or f"t{i}"
        return self.names[i]


def _same_pads(size, k, stride):
    out = -(-size // stride)
    total = max((out - 1) * stride + k - size, 0)
    return total // 2, total - total // 2


def _pads(b, x_index, opts, kh, kw):
    """ONNX pads [top, left, bottom, right] reproducing TFLite's padding."""
    if opts["padding"] == "VALID":
        return [0, 0, 0, 0]
    _, h, w, _ = b.g.tensors[x_index].shape
    top, bottom = _same_pads(h, kh, opts["stride_h"])
    left, right = _same_pads(w, kw, opts["stride_w"])
    return [top, left, bottom, right]


def _activation(b, name, act, out):
    """Applies a fused activation to value `name`, producing `out`."""
    if act == 0:
        return name
    if act == 1:
        b.node("Relu", [name], [out])
    elif act == 3:
        b.node("Clip", [name], [out], min=0.0, max=6.0)
    else:
        raise ValueError(f"fused activation {act} not supported")
    return out


def _emit(b, op):
    o, ins = op.options, op.inputs
    if op.op in ("CONV_2D", "DEPTHWISE_CONV_2D"):
        w, bias = b.consts[ins[1]], b.consts[ins[2]]
        _, kh, kw, _ = w.shape
        if op.op == "CONV_2D":
            weight, group = w.transpose(0, 3, 1, 2), 1  # OHWI -> OIHW
        else:
            weight, group = w.transpose(3, 0, 1, 2), w.shape[3]  # 1HWC -> C1HW
        out = b.out(op)
        conv = out if o["act"] == 0 else b.fresh("conv")
        b.node("Conv", [b.value(ins[0]), b.init(weight, "w"), b.init(bias, "b")], [conv],
               kernel_shape=[kh, kw], strides=[o["stride_h"], o["stride_w"]],
               pads=_pads(b, ins[0], o, kh, kw), group=group)
        _activation(b, conv, o["act"], out)
    elif op.op == "ADD":
        out = b.out(op)
        s = out if o["act"] == 0 else b.fresh("add")
        b.node("Add", [b.value(ins[0]), b.value(ins[1])], [s])
        _activation(b, s, o["act"], out)
    elif op.op == "PRELU":
        alpha = b.consts[ins[1]].reshape(-1, 1, 1)  # [1,1,C] -> [C,1,1] for NCHW
        b.node("PRelu", [b.value(ins[0]), b.init(alpha, "alpha")], [b.out(op)])
    elif op.op == "MAX_POOL_2D":
        kh, kw = o["filter_h"], o["filter_w"]
        out = b.out(op)
        b.node("MaxPool", [b.value(ins[0])], [out], kernel_shape=[kh, kw],
               strides=[o["stride_h"], o["stride_w"]], pads=_pads(b, ins[0], o, kh, kw))
    elif op.op == "PAD":
        p = b.consts[ins[1]].astype(np.int64)  # NHWC rows [before, after]
        nchw = p[[0, 3, 1, 2]]
        b.node("Pad", [b.value(ins[0]), b.init(np.concatenate([nchw[:, 0], nchw[:, 1]]), "pads")],
               [b.out(op)], mode="constant")
    elif op.op == "RESIZE_BILINEAR":
        assert o["half_pixel_centers"] and not o["align_corners"]
        _, _, _, c = b.g.tensors[op.outputs[0]].shape
        size = b.consts[ins[1]].astype(np.int64)
        sizes = np.array([1, c, size[0], size[1]], np.int64)
        b.node("Resize", [b.value(ins[0]), b.init(np.zeros(0, np.float32), "roi"),
                          b.init(np.zeros(0, np.float32), "scales"), b.init(sizes, "sizes")],
               [b.out(op)], mode="linear", coordinate_transformation_mode="half_pixel")
    elif op.op == "RESHAPE":
        x = b.value(ins[0])
        if len(b.g.tensors[ins[0]].shape) == 4 and ins[0] not in b.plain:  # back to NHWC
            t = b.fresh("nhwc")
            b.node("Transpose", [x], [t], perm=[0, 2, 3, 1])
            x = t
        shape = b.consts[ins[1]] if len(ins) > 1 else np.array(o["new_shape"])
        b.node("Reshape", [x, b.init(shape.astype(np.int64), "shape")], [b.out(op)])
        if len(b.g.tensors[op.outputs[0]].shape) == 4:
            b.plain.add(op.outputs[0])
    elif op.op == "CONCATENATION":
        rank = len(b.g.tensors[op.outputs[0]].shape)
        if rank == 4 and not all(i in b.plain for i in ins):
            raise ValueError("CONCATENATION of 4-D NCHW tensors is not supported")
        assert o["act"] == 0
        b.node("Concat", [b.value(i) for i in ins], [b.out(op)], axis=o["axis"] % rank)
        if rank == 4:
            b.plain.add(op.outputs[0])
    elif op.op == "MEAN":
        axes = sorted(int(a) for a in b.consts[ins[1]])
        if axes != [1, 2] or o["keep_dims"]:
            raise ValueError(f"MEAN over {axes} keep_dims={o['keep_dims']} not supported")
        g = b.fresh("gap")
        b.node("GlobalAveragePool", [b.value(ins[0])], [g])
        b.node("Flatten", [g], [b.out(op)], axis=1)
    elif op.op == "FULLY_CONNECTED":
        assert o["weights_format"] == 0 and not o["keep_num_dims"]
        w = b.consts[ins[1]]
        bias = b.consts[ins[2]] if len(ins) > 2 and ins[2] >= 0 else np.zeros(w.shape[0])
        out = b.out(op)
        y = out if o["act"] == 0 else b.fresh("fc")
        b.node("Gemm", [b.value(ins[0]), b.init(w, "w"), b.init(bias, "b")], [y], transB=1)
        _activation(b, y, o["act"], out)
    elif op.op == "LOGISTIC":
        b.node("Sigmoid", [b.value(ins[0])], [b.out(op)])
    else:
        raise ValueError(f"operator {op.op} is not supported by the converter")


def convert(tflite_path):
    g = tflite_reader.read(tflite_path)
    b = _Builder(g)
    kinds = {op.op for op in b.ops}
    if "RESIZE_BILINEAR" in kinds and any(op.options.get("act") == 3 for op in b.ops):
        raise ValueError("a model with both RELU6 and RESIZE_BILINEAR has no OpenCV-4.6 opset")
    opset = 11 if "RESIZE_BILINEAR" in kinds else 10
    if len(g.inputs) != 1:
        raise ValueError("expected one input")
    _, h, w, c = g.tensors[g.inputs[0]].shape
    b.names[g.inputs[0]] = "input"
    for op in b.ops:
        _emit(b, op)
    kind = model_kind(g)
    outputs = []
    for name, i in zip(OUTPUT_NAMES[kind], g.outputs):
        b.node("Identity", [b.value(i)], [name])
        outputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT,
                                                     list(g.tensors[i].shape)))
    graph = helper.make_graph(
        b.nodes, kind, [helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, c, h, w])],
        outputs, b.inits)
    model = helper.make_model(graph, producer_name="hoikit tflite_to_onnx",
                              opset_imports=[helper.make_opsetid("", opset)])
    model.ir_version = 7
    onnx.checker.check_model(model)
    return model


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    onnx.save(convert(argv[1]), argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
