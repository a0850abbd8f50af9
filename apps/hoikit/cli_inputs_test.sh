#!/bin/sh
# CLI test of what a user hands hoikit and where it writes: the hands simulators refuse
# a non-empty folder without --force, a 10-frame multi-view session works, sync names a
# camera left from another session, exit codes follow one rule (missing input 3,
# unreadable input or unwritable output 4, never "internal error" for a folder that
# cannot be created), and --out writes through symbolic links, FIFOs and '-'.
# Usage: cli_inputs_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"
image="$(dirname "$0")/../../tests/data/hands/left_palm_a.jpg"

no_internal() {  # the last command's stderr has no "internal error"
  if grep -q "internal error" "$tmp/err"; then fail "internal error: $(cat "$tmp/err")"; fi
}
err_has() {  # err_has TEXT: the last command's stderr contains TEXT
  grep -q -F -- "$1" "$tmp/err" || fail "stderr lacks '$1': $(cat "$tmp/err")"
}

# --- The hands simulators refuse a non-empty folder without --force.
mkdir -p "$tmp/full"
echo x >"$tmp/full/notes.txt"
expect 2 "$hoikit" simulate hands-multiview --out "$tmp/full" --frames 10 --cameras 3
err_has "--force"
[ ! -e "$tmp/full/rig.yaml" ] || fail "hands-multiview wrote into a non-empty folder"
mono="--subjects 1 --frames-per-distance 1 --distances-cm 30 --fit-frames 20 --calibration-frames 20"
expect 2 "$hoikit" simulate hands-mono --out "$tmp/full" $mono
err_has "--force"
[ ! -e "$tmp/full/session.json" ] || fail "hands-mono wrote into a non-empty folder"

# --- A 10-frame session (the late start scales with the frames), synchronised.
expect 0 "$hoikit" simulate --quiet hands-multiview --out "$tmp/mv" --frames 10 --cameras 4
expect 0 "$hoikit" sync --quiet "$tmp/mv"
[ -s "$tmp/mv/sync/matches.csv" ] || fail "sync wrote no matches"
# Again into the same folder: refused; with --force, 3 cameras replace the 4.
expect 2 "$hoikit" simulate hands-multiview --out "$tmp/mv" --frames 10 --cameras 3
expect 0 "$hoikit" simulate --quiet hands-multiview --out "$tmp/mv" --frames 10 \
  --cameras 3 --force
[ ! -e "$tmp/mv/timestamps/cam03.csv" ] || fail "--force left the fourth camera's files"
[ ! -e "$tmp/mv/sync/matches.csv" ] || fail "--force left the old synchronisation"
expect 0 "$hoikit" simulate --quiet hands-mono --out "$tmp/mono" $mono
expect 2 "$hoikit" simulate hands-mono --out "$tmp/mono" $mono
expect 0 "$hoikit" simulate --quiet hands-mono --out "$tmp/mono" $mono --force

# --- sync names a camera left from another session (exit 3, no map::at).
cp "$tmp/mv/timestamps/cam00.csv" "$tmp/mv/timestamps/cam09.csv"
expect 3 "$hoikit" sync "$tmp/mv"
err_has "cam09"
no_internal
mv "$tmp/mv/rig.yaml" "$tmp/mv_rig.yaml"  # without the rig, the truth lacks it
expect 3 "$hoikit" sync "$tmp/mv"
err_has "cam09"
err_has "cameras.csv"
no_internal
mv "$tmp/mv_rig.yaml" "$tmp/mv/rig.yaml"
rm "$tmp/mv/timestamps/cam09.csv"

# --- A folder that cannot be created (under a regular file): exit 4 naming it.
echo x >"$tmp/plain"
expect 4 "$hoikit" sync "$tmp/mv" --out "$tmp/plain/sync"
err_has "$tmp/plain/sync"
no_internal
expect 4 "$hoikit" simulate hands-multiview --out "$tmp/plain/mv" --frames 10
err_has "$tmp/plain/mv"
no_internal
expect 4 "$hoikit" hands detect --image "$image" --draw "$tmp/plain/drawings"
err_has "$tmp/plain/drawings"
no_internal

# --- A missing input is bad input (3) in every command; a folder where a file belongs
# too; an input the system refuses to read (a link loop) is I/O (4).
none="$tmp/does_not_exist"
expect 3 "$hoikit" locate "$none"
err_has "$none"
expect 3 "$hoikit" track "$none"
err_has "$none"
expect 3 "$hoikit" sync "$none"
err_has "$none"
expect 3 "$hoikit" compare "$none"
expect 3 "$hoikit" range --camera "$none.yaml" --keypoints -
err_has "$none.yaml"
expect 3 "$hoikit" range --camera "$tmp/mono/camera.yaml" --keypoints "$none.jsonl"
err_has "$none.jsonl"
expect 3 "$hoikit" range eval "$none"
expect 3 "$hoikit" hands detect --image "$none.jpg"
expect 3 "$hoikit" hands import --format mediapipe --input "$none.json" --camera c \
  --out "$tmp/k.jsonl"
err_has "$none.json"
expect 3 "$hoikit" eval hand --pred "$none.json" --gt "$none.json"
expect 3 "$hoikit" range --camera "$tmp/mono" --keypoints -
err_has "folder"
ln -s loop_b "$tmp/loop_a"
ln -s loop_a "$tmp/loop_b"
expect 4 "$hoikit" range --camera "$tmp/loop_a" --keypoints -
err_has "$tmp/loop_a"

# --- A rig with an absurd translation is refused on reading, naming file and key.
sed '/^ *cam_from_table:/,/data:/ s/data: \[ *\([^,]*\), *\([^,]*\), *\([^,]*\), *\([^,]*\),/data: [ \1, \2, \3, 1e300,/' \
  "$tmp/mv/rig.yaml" >"$tmp/absurd_rig.yaml"
cmp -s "$tmp/mv/rig.yaml" "$tmp/absurd_rig.yaml" && fail "the rig was not altered"
expect 3 "$hoikit" hands triangulate "$tmp/mv" --rig "$tmp/absurd_rig.yaml"
err_has "absurd_rig.yaml"
err_has "cam_from_table"
err_has "1e+300 m"

# --- --out writes through what it names (range calibrate writes one file).
calibrate() {  # calibrate OUT: the Algorithm 1 calibration of the mono session to OUT
  "$hoikit" range calibrate --camera "$tmp/mono/camera.yaml" \
    --keypoints "$tmp/mono/keypoints/calibration_s0.jsonl" --distance 0.40 --out "$1"
}
# A symbolic link: its target is written and the link kept.
mkdir -p "$tmp/real"
echo old >"$tmp/real/cal.json"
ln -s real/cal.json "$tmp/link.json"
expect 0 calibrate "$tmp/link.json"
[ -L "$tmp/link.json" ] || fail "the symbolic link was replaced"
grep -q '"palm' "$tmp/real/cal.json" || fail "the link's target was not written"
# A dangling link: its target is created.
ln -s real/new.json "$tmp/dangling.json"
expect 0 calibrate "$tmp/dangling.json"
[ -L "$tmp/dangling.json" ] && [ -s "$tmp/real/new.json" ] || fail "dangling link"
# A FIFO (as a device would be): written directly, a waiting reader gets the file, the
# FIFO stays a FIFO. Also through a symbolic link to the FIFO.
for out in fifo fifo_link; do
  rm -f "$tmp/fifo" "$tmp/fifo_link" "$tmp/got"
  mkfifo "$tmp/fifo"
  ln -s fifo "$tmp/fifo_link"
  timeout 30 cat "$tmp/fifo" >"$tmp/got" &
  reader=$!
  expect 0 calibrate "$tmp/$out"
  wait "$reader"
  [ -p "$tmp/fifo" ] || fail "--out $out: the FIFO was replaced"
  grep -q '"palm' "$tmp/got" || fail "--out $out: the reader got nothing"
done
# '-': the file on stdout, the summary on stderr.
expect 0 calibrate -
grep -q '"palm' "$tmp/out" || fail "--out - wrote nothing to stdout"
[ ! -e ./- ] || fail "--out - created a file named '-'"
grep -q "hand from" "$tmp/err" || fail "no summary on stderr: $(cat "$tmp/err")"

rm -rf "$tmp"
echo "cli inputs: ok"
