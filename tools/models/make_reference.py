"""Evaluates a TFLite model with the independent numpy reference (tflite_reference.py)
on a fixed input and writes the input and the outputs for the C++ conversion test.

  usage: make_reference.py MODEL.tflite OUT.bin [IMAGE.ppm]

The input is the binary PPM IMAGE resized (nearest) to the model's input size, or,
without it, a seeded smooth random image; values in [0, 1] like the detector feeds, or
in [-1, 1] for Objectron's SSD detector (its "normalized_input_image_tensor").
OUT.bin layout (little endian): b"HKRF", uint32 count, then per array: uint32 name
length, name (UTF-8), uint32 rank, uint32 dims[rank], float32 data (row-major). The
first array is "input" in NCHW (what the ONNX model takes); the others carry the ONNX
output names (tflite_to_onnx.OUTPUT_NAMES) in TFLite's shapes.
"""

import struct
import sys

import numpy as np

import tflite_reader
import tflite_reference
import tflite_to_onnx


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError(f"{path}: expected an 8-bit binary PPM (P6)")
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + w * h * 3], np.uint8).reshape(h, w, 3)


def make_input(shape, image_path):
    _, h, w, _ = shape
    if image_path:
        img = read_ppm(image_path)
        ys = (np.arange(h) * img.shape[0] // h)
        xs = (np.arange(w) * img.shape[1] // w)
        return (img[ys][:, xs] / 255.0)[None].astype(np.float32)
    rng = np.random.default_rng(20230203)
    coarse = rng.random((1, h // 16 + 1, w // 16 + 1, 3))
    smooth = np.repeat(np.repeat(coarse, 16, axis=1), 16, axis=2)[:, :h, :w]
    return np.clip(0.8 * smooth + 0.2 * rng.random((1, h, w, 3)), 0, 1).astype(np.float32)


def write(path, arrays):
    with open(path, "wb") as f:
        f.write(b"HKRF" + struct.pack("<I", len(arrays)))
        for name, a in arrays:
            a = np.ascontiguousarray(a, "<f4")
            f.write(struct.pack("<I", len(name)) + name.encode())
            f.write(struct.pack("<I", a.ndim) + struct.pack(f"<{a.ndim}I", *a.shape))
            f.write(a.tobytes())


def main(argv):
    if len(argv) not in (3, 4):
        sys.stderr.write(__doc__)
        return 2
    g = tflite_reader.read(argv[1])
    x = make_input(g.tensors[g.inputs[0]].shape, argv[3] if len(argv) == 4 else None)
    if tflite_to_onnx.model_kind(g) == "ssd":
        x = 2.0 * x - 1.0
    outs = tflite_reference.evaluate(g, [x])
    names = tflite_to_onnx.OUTPUT_NAMES[tflite_to_onnx.model_kind(g)]
    write(argv[2], [("input", x.transpose(0, 3, 1, 2))] + list(zip(names, outs)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
