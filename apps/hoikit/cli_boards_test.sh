#!/bin/sh
# CLI test of the board kinds and the rig formats: `hoikit board` writes PDF, SVG and PNG
# at true size and refuses other names; bad board specs (a dictionary too small, a
# marker not smaller than its square) are usage errors naming what is wrong, and in a
# session.yaml bad input naming the file, line and field;
# `hoikit rig convert` round-trips a rig through Kalibr's camchain and back, refuses a
# model the target cannot hold, and names the file and field of a foreign file with an
# unknown distortion model or a missing camera.
# Usage: cli_boards_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" board --board charuco:9x7:0.06:0.045:DICT_6X6_1000 --out "$tmp/b.svg"
grep -q 'width="560.0000mm"' "$tmp/b.svg" || fail "SVG not at true size"
expect 0 "$hoikit" board --board aprilgrid:6x6:0.088:0.3 --out "$tmp/g.png" --dpi 50
grep -q "at 50 dpi" "$tmp/out" || fail "PNG report lacks its dpi: $(cat "$tmp/out")"
expect 0 "$hoikit" board --board charuco:9x7:0.06:0.045:DICT_6X6_1000 --out "$tmp/b.pdf"
# 560 x 440 mm + 6 mm of caption, in points.
grep -q '/MediaBox \[0 0 1587.4016 1264.2520\]' "$tmp/b.pdf" || fail "PDF not at true size"
expect 2 "$hoikit" board --board aprilgrid:6x6:0.088:0.3 --out "$tmp/g.eps"
err_has ".pdf, .svg or .png"
expect 2 "$hoikit" board --board charuco:12x12:0.05:0.04:DICT_4X4_50 --out "$tmp/x.svg"
err_has "has 50 markers"
expect 2 "$hoikit" board --board charuco:9x7:0.06:0.06:DICT_6X6_1000 --out "$tmp/x.svg"
err_has "smaller than the square"

# A session.yaml naming a ChArUco board whose dictionary is too small: file, line, field.
mkdir -p "$tmp/session"
cat >"$tmp/session/session.yaml" <<'YAML'
%YAML:1.0
---
format: hoikit-session
format_version: 1
cameras: [ cam0 ]
image_width: 1280
image_height: 720
markers:
   aruco_dictionary: DICT_4X4_250
   marker_side_m: 0.04
board:
   spec: "charuco:12x12:0.05:0.04:DICT_4X4_50"
capture:
   num_steps: 0
   step_rotation_rad: 0.
YAML
expect 3 "$hoikit" calibrate "$tmp/session"
err_has "session.yaml:12: board.spec:"
err_has "has 50 markers"

# A Kalibr chain in its documented layout, converted to hoikit and back.
cat >"$tmp/camchain.yaml" <<'YAML'
cam0:
  camera_model: pinhole
  intrinsics: [461.629, 460.152, 362.680, 246.049]
  distortion_model: radtan
  distortion_coeffs: [-0.27695497, 0.06712482, 0.00087538, 0.00011556]
  rostopic: /left/image_raw
  resolution: [752, 480]
cam1:
  camera_model: pinhole
  intrinsics: [460.252, 458.847, 371.502, 253.394]
  distortion_model: radtan
  distortion_coeffs: [-0.2762, 0.0670, 0.0002, 0.0001]
  T_cn_cnm1:
  - [ 0.99998854, 0.00216014, 0.00427195,-0.11003785]
  - [-0.00221074, 0.99992702, 0.01187697, 0.00045364]
  - [-0.00424598,-0.01188627, 0.99992034,-0.00064398]
  - [0.0, 0.0, 0.0, 1.0]
  rostopic: /right/image_raw
  resolution: [752, 480]
YAML
expect 0 "$hoikit" rig convert "$tmp/camchain.yaml" "$tmp/rig.yaml"
grep -q "left" "$tmp/rig.yaml" || fail "camera names lost"
expect 0 "$hoikit" rig convert "$tmp/rig.yaml" "$tmp/back_camchain.yaml"
grep -q -- "-0.11003785" "$tmp/back_camchain.yaml" || fail "T_cn_cnm1 changed"
expect 0 "$hoikit" rig convert "$tmp/rig.yaml" "$tmp/sparse" --to colmap
[ -f "$tmp/sparse/cameras.txt" ] || fail "no cameras.txt"
expect 2 "$hoikit" rig convert "$tmp/rig.yaml" "$tmp/x.bin"
err_has "--from / --to"
sed 's/distortion_model: radtan/distortion_model: fov/' "$tmp/camchain.yaml" >"$tmp/fov_camchain.yaml"
expect 3 "$hoikit" rig convert "$tmp/fov_camchain.yaml" "$tmp/y.yaml"
err_has "fov_camchain.yaml"
err_has "cam0.distortion_model"
printf '%%YAML:1.0\n---\nnb_camera: 2\n' >"$tmp/calibrated_cameras_data.yml"
expect 3 "$hoikit" rig convert "$tmp/calibrated_cameras_data.yml" "$tmp/z.yaml"
err_has "camera_0"
echo "cli.boards: ok"
