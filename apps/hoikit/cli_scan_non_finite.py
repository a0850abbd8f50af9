#!/usr/bin/env python3
"""Scans every file under a folder for non-finite numbers (NaN, +-infinity).

hoikit never writes NaN or infinity into a result (docs/fuzzing.md): a value it cannot
compute is left out, written as JSON null where the format documents an absent value, or
the command fails. This scanner checks that on whatever a run wrote:

  .json / .jsonl   parsed strictly: NaN, Infinity and -Infinity are refused
  .html            each <script type="application/json"> block parsed strictly, and the
                   text outside scripts and styles scanned as words
  .ply             binary little-endian bodies decoded (every float / double checked);
                   ASCII bodies scanned as words
  .png             skipped (pixels, not numbers a reader parses)
  anything else    scanned as words when it is UTF-8 text (CSV, YAML, MeshLab .mlp,
                   OBJ, text tables): nan, inf, infinity and YAML's .nan / .inf, any
                   case and sign

Usage: cli_scan_non_finite.py FOLDER. Prints one line per finding (file:line: token) and
exits 1 when there is any, else prints "scanned N files (...), no non-finite number"
and exits 0.
"""
import collections
import json
import math
import pathlib
import re
import struct
import sys

WORD = re.compile(r"(?i)(?<![\w.])[-+]?\.?(nan|inf|infinity)(?![\w])")
SCRIPT_JSON = re.compile(
    r'<script type="application/json"[^>]*>(.*?)</script>', re.S)
SCRIPT_OR_STYLE = re.compile(r"<(script|style)\b.*?</\1>", re.S)
PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h",
             "int16": "h", "ushort": "H", "uint16": "H", "int": "i", "int32": "i",
             "uint": "I", "uint32": "I", "float": "f", "float32": "f",
             "double": "d", "float64": "d"}


def refuse_constant(name):
    raise ValueError(name)


def words(text, path, findings):
    for number, line in enumerate(text.splitlines(), 1):
        for match in WORD.finditer(line):
            findings.append(f"{path}:{number}: {match.group(0)}")


def strict_json(text, path, where, findings):
    try:
        json.loads(text, parse_constant=refuse_constant)
    except ValueError as error:
        findings.append(f"{path}:{where}: {error}")


def scan_json_lines(text, path, findings):
    for number, line in enumerate(text.splitlines(), 1):
        if line.strip():
            strict_json(line, path, number, findings)


def scan_html(text, path, findings):
    for block in SCRIPT_JSON.findall(text):
        strict_json(block, path, "script", findings)
    words(SCRIPT_OR_STYLE.sub("", text), path, findings)


def scan_ply(data, path, findings):
    end = data.find(b"end_header\n")
    if end < 0:
        findings.append(f"{path}: no end_header")
        return
    header = data[:end].decode("ascii", "replace").splitlines()
    body = data[end + len(b"end_header\n"):]
    if "format ascii 1.0" in header:
        words(body.decode("ascii", "replace"), path, findings)
        return
    elements = []  # (count, [struct code per property]); lists are not written by hoikit
    for line in header:
        fields = line.split()
        if fields[:1] == ["element"]:
            elements.append((int(fields[2]), []))
        elif fields[:1] == ["property"] and fields[1] == "list":
            elements[-1][1].append(("list", PLY_TYPES[fields[2]], PLY_TYPES[fields[3]]))
        elif fields[:1] == ["property"]:
            elements[-1][1].append(PLY_TYPES[fields[1]])
    offset = 0
    for count, properties in elements:
        for _ in range(count):
            for prop in properties:
                if isinstance(prop, tuple):
                    (n,) = struct.unpack_from("<" + prop[1], body, offset)
                    offset += struct.calcsize(prop[1]) + n * struct.calcsize(prop[2])
                    continue
                (value,) = struct.unpack_from("<" + prop, body, offset)
                offset += struct.calcsize(prop)
                if prop in "fd" and not math.isfinite(value):
                    findings.append(f"{path}: non-finite {value} in the binary body")


def main():
    root = pathlib.Path(sys.argv[1])
    findings = []
    kinds = collections.Counter()
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        suffix = path.suffix.lower()
        if suffix == ".png":
            kinds["png skipped"] += 1
            continue
        data = path.read_bytes()
        if suffix == ".ply":
            scan_ply(data, path, findings)
            kinds["ply"] += 1
            continue
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            kinds["binary skipped"] += 1
            continue
        if suffix == ".json":
            strict_json(text, path, 1, findings)
        elif suffix == ".jsonl":
            scan_json_lines(text, path, findings)
        elif suffix == ".html":
            scan_html(text, path, findings)
        else:
            words(text, path, findings)
        kinds[suffix.lstrip(".") or "no extension"] += 1
    for finding in findings:
        print(finding)
    summary = ", ".join(f"{n} {kind}" for kind, n in sorted(kinds.items()))
    if findings:
        print(f"{len(findings)} non-finite numbers in {root} ({summary})")
        return 1
    print(f"scanned {sum(kinds.values())} files ({summary}), no non-finite number")
    return 0


if __name__ == "__main__":
    sys.exit(main())
