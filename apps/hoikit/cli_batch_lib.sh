# Shared by the batch CLI tests (sourced after cli_test_lib.sh): `make_sessions N`
# writes one small synthetic box session, $tmp/ref run once with plain `hoikit run`
# (one thread), and N copies $tmp/s1..sN of the unrun session; `same_results S`
# checks that session S's files are those of $tmp/ref (numbers to their last bits), but for the
# session's own path and the timings (timing_s) in the JSON summaries.

make_sessions() {  # make_sessions N
  expect 0 "$hoikit" simulate --quiet box --out "$tmp/base" --width 640 --height 360 \
    --steps 2 --calib-views 6
  i=1
  while [ "$i" -le "$1" ]; do
    cp -r "$tmp/base" "$tmp/s$i"
    i=$((i + 1))
  done
  cp -r "$tmp/base" "$tmp/ref"
  expect 0 "$hoikit" run --quiet --threads 1 "$tmp/ref"
}

same_results() {  # same_results SESSION
  /usr/bin/python3 - "$tmp/ref" "$1" <<'PY' || fail "$1 differs from a plain hoikit run"
import json, os, re, sys
ref, ses = sys.argv[1], sys.argv[2]
def files(root):
    out = set()
    for d, subdirs, names in os.walk(root):
        subdirs[:] = [x for x in subdirs if x != ".hoikit_batch"]
        out |= {os.path.relpath(os.path.join(d, n), root) for n in names}
    return out
# The same text with every number equal to 1e-6 (relative, or absolute below 1: SI units,
# so a micrometre or a microradian). Two processes do not compute to the last bit alike:
# Eigen's vectorised loops group sums by the heap alignment of their buffers, and the
# fits carry those bits on, the intrinsics' covariance to its 12th digit and the
# fingertip poses (a weakly constrained fit) to ~1e-7. A batch that ran a stage with
# other inputs or options differs far more than that.
NUMBER = re.compile(rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
def same_but_last_bits(x, y):
    if NUMBER.sub(b"#", x) != NUMBER.sub(b"#", y):
        return False
    for p, q in zip(NUMBER.findall(x), NUMBER.findall(y)):
        u, v = float(p), float(q)
        if abs(u - v) > 1e-6 * (1.0 + max(abs(u), abs(v))):
            return False
    return True
a, b = files(ref), files(ses)
bad = sorted(a ^ b)
for f in sorted(a & b):
    x, y = open(os.path.join(ref, f), "rb").read(), open(os.path.join(ses, f), "rb").read()
    # Summaries name their output files by path (the session's own path differs) and
    # say how long each part took (timing_s): all else must be the same, numbers to their
    # last bits (same_but_last_bits).
    x, y = x.replace(ref.encode(), b"S"), y.replace(ses.encode(), b"S")
    if x != y and f.endswith(".json"):
        def untimed(j):
            if isinstance(j, dict):
                return {k: untimed(v) for k, v in j.items() if k != "timing_s"}
            return [untimed(v) for v in j] if isinstance(j, list) else j
        x, y = untimed(json.loads(x)), untimed(json.loads(y))
    if x != y and not isinstance(x, bytes):
        x, y = json.dumps(x).encode(), json.dumps(y).encode()
    if x != y and not same_but_last_bits(x, y):
        bad.append(f)
if bad:
    print("FAIL: differs from the plain run:", bad[:5])
    sys.exit(1)
PY
}

# The CSV table without the columns that hold times, with each session's own path
# replaced by S, sorted: for comparing two batches' tables.
table_figures() {  # table_figures TABLE.csv
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keep = [c for c in rows[0] if c not in ("session", "seconds") and "timing" not in c]
for r in sorted(rows, key=lambda r: r["session"]):
    print(",".join(r[c].replace(r["session"], "S") for c in keep))
PY
}
