#!/bin/sh
# CLI test of the names a user gives hoikit: an option naming a camera that does not
# exist (calibrate --model CAMERA=MODEL, sync and hands triangulate --reference) is
# refused naming the camera and the cameras there are; a fingertip that is not a plain
# name (markers/fingertips.csv, session.yaml) is refused with file, line and field, and
# the fingertips of session.yaml and the parts of the map must agree.
# Usage: cli_names_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

# --- A camera that does not exist, in per-camera options.
expect 0 "$hoikit" simulate box --quiet --out "$tmp/box" --width 320 --height 180 \
  --steps 1 --calib-views 1
expect 2 "$hoikit" calibrate --quiet "$tmp/box" --model lfet=fisheye
err_has "--model: no camera 'lfet' among the cameras calibrated: left, right, top, front"
[ ! -e "$tmp/box/results/intrinsics" ] || fail "calibrate wrote with an unknown camera"
mkdir -p "$tmp/imgs"
cp "$tmp/box/calib/left/"* "$tmp/imgs/"
expect 2 "$hoikit" calibrate --quiet --images left="$tmp/imgs" --board chessboard:9x6:0.03 \
  --out "$tmp/left.yaml" --model right=fisheye
err_has "no camera 'right' among the cameras calibrated: left"

expect 0 "$hoikit" simulate --quiet hands-multiview --out "$tmp/mv" --frames 10 --cameras 3
expect 2 "$hoikit" sync --quiet "$tmp/mv" --reference cam9
err_has "--reference: no camera 'cam9' among the cameras with timestamps: cam00, cam01, cam02"
expect 2 "$hoikit" hands triangulate --quiet "$tmp/mv" --reference cam9
err_has "--reference: no camera 'cam9' among the rig's cameras: cam00, cam01, cam02"
[ ! -e "$tmp/mv/hands/keypoints3d.jsonl" ] || fail "triangulate wrote with an unknown camera"

# --- Fingertip names: a part with a space (line 2 of the map holds the first thumb row).
cp -r "$tmp/box" "$tmp/space"
sed 's/^thumb,/thumb tip,/' "$tmp/box/markers/fingertips.csv" >"$tmp/space/markers/fingertips.csv"
expect 3 "$hoikit" track --quiet "$tmp/space" --rig "$tmp/space/ground_truth/rig.yaml"
err_has "$tmp/space/markers/fingertips.csv:2: part: part name 'thumb tip' is not a plain name"
[ ! -e "$tmp/space/results/fingertip_poses.yaml" ] || fail "track wrote with a bad part name"
# ... in session.yaml: the key's line.
cp -r "$tmp/box" "$tmp/yaml"
sed 's/^fingertips: \[ thumb,/fingertips: [ thumb tip,/' "$tmp/box/session.yaml" \
  >"$tmp/yaml/session.yaml"
line=$(grep -n '^fingertips:' "$tmp/yaml/session.yaml" | cut -d: -f1)
expect 3 "$hoikit" track --quiet "$tmp/yaml" --rig "$tmp/yaml/ground_truth/rig.yaml"
err_has "$tmp/yaml/session.yaml:$line: fingertips: fingertip 'thumb tip' is not a plain name"
# ... a valid part name that session.yaml does not list (the thumb would be lost).
cp -r "$tmp/box" "$tmp/other"
sed 's/^thumb,/thumb_tip,/' "$tmp/box/markers/fingertips.csv" >"$tmp/other/markers/fingertips.csv"
expect 3 "$hoikit" track --quiet "$tmp/other" --rig "$tmp/other/ground_truth/rig.yaml"
err_has "part 'thumb_tip' is not a fingertip of $tmp/other/session.yaml (thumb, index, middle, pinky)"
echo "cli names: ok"
