#!/bin/sh
# CLI test of `hoikit calibrate --images` on OpenCV's real stereo sample (Debian package
# opencv-doc: left01..14.jpg, right01..14.jpg, no 10; a 9x6 board of 25 mm squares):
#  - paired as shipped: the rig (83 mm baseline) and one set of intrinsics, the same in
#    the rig file and the table;
#  - views paired one moment off (right02 saved as right01, ...) and two folders of
#    unsynchronised views sharing file names: exit 3, the diagnosis, no rig written
#    (each camera's intrinsics are);
#  - --out with another extension than .yaml/.yml: exit 2 before any work;
#  - a truncated JPEG, a PNG with a damaged metadata chunk and a Ceres solve that
#    warns: nothing from libjpeg, libpng or glog on stderr, the JPEG's problem named in
#    hoikit's report.
# Usage: cli_calibrate_test.sh HOIKIT TMPDIR [SAMPLES]; exit 77 (skipped) without the
# sample images.
set -u
hoikit=$1
tmp=$2
data=${3:-/usr/share/doc/opencv-doc/examples/data}
if [ ! -f "$data/left01.jpg" ]; then
  echo "skipped: OpenCV's sample images are not in $data (install opencv-doc)"
  exit 77
fi
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"
board="--board chessboard:9x6:0.025 --detector classic"
moments="01 02 03 04 05 06 07 08 09 11 12 13 14"
next() {  # the moment after $1, cyclically
  echo "$moments 01" | tr ' ' '\n' | grep -A1 -x "$1" | tail -n 1
}
no_library_noise() {  # stderr of the last command holds only hoikit's own messages
  if grep -E "libpng|Corrupt JPEG|Premature end|InitGoogleLogging|trust_region|^[WEI][0-9]{4} " "$tmp/err"; then
    fail "library messages on stderr ($1)"
  fi
}
mkdir -p "$tmp/left" "$tmp/right" "$tmp/right_off" "$tmp/a" "$tmp/b"
for m in $moments; do
  cp "$data/left$m.jpg" "$tmp/left/"
  cp "$data/right$m.jpg" "$tmp/right/"
  cp "$data/right$(next "$m").jpg" "$tmp/right_off/right$m.jpg"
  # Unsynchronised: the same camera's views, the second folder two moments later,
  # under the same file names.
  cp "$data/left$m.jpg" "$tmp/a/$m.jpg"
  cp "$data/left$(next "$(next "$m")").jpg" "$tmp/b/$m.jpg"
done

# Paired as shipped.
expect 0 "$hoikit" calibrate --images left="$tmp/left" --images right="$tmp/right" $board \
  --out "$tmp/rig.yaml"
no_library_noise "stereo"
[ -s "$tmp/rig.yaml" ] || fail "the rig was not written"
awk '$1 == "right" && NF == 7 { if ($2 < 0.080 || $2 > 0.087) exit 1; found = 1 }
     END { exit !found }' "$tmp/out" || { cat "$tmp/out"; fail "baseline not ~83 mm"; }
# One set of intrinsics: the rig file's fx and cx of each camera are the table's.
for cam in left right; do
  file_values=$(awk -v cam="$cam" '
    $0 ~ "^   " cam ":$" { inside = 1; next }
    inside && /^   [a-z]/ { inside = 0 }
    inside && /camera_matrix/ { matrix = 1 }
    inside && matrix && /data: \[/ {
      sub(/.*\[ */, ""); gsub(/,/, " "); printf "%.3f %.3f", $1, $3; exit }' "$tmp/rig.yaml")
  table_values=$(awk -v cam="$cam" '$1 == cam && NF == 14 { print $9, $11; exit }' "$tmp/out")
  [ -n "$file_values" ] || fail "no camera_matrix for $cam in rig.yaml"
  [ "$file_values" = "$table_values" ] ||
    fail "$cam: rig.yaml has fx cx $file_values, the table $table_values"
done
grep -q "left: the joint values of the shared-board rig" "$tmp/out" ||
  fail "the table does not say its intrinsics are the rig's"

# Mis-paired: exit 3, the diagnosis naming moments, no rig, each camera's intrinsics.
expect 3 "$hoikit" calibrate --images left="$tmp/left" --images right="$tmp/right_off" \
  $board --out "$tmp/off/rig.yaml"
no_library_noise "mis-paired"
grep -q "views of left and right do not show the same board pose: are they paired?" \
  "$tmp/err" || { cat "$tmp/err"; fail "no diagnosis for mis-paired views"; }
grep -q "the worst: moment [0-9]" "$tmp/err" || fail "the worst moments are not named"
[ -e "$tmp/off/rig.yaml" ] && fail "a rig was written from mis-paired views"
[ -s "$tmp/off/rig_left.yaml" ] && [ -s "$tmp/off/rig_right.yaml" ] ||
  fail "the cameras' own intrinsics were not written"

# Unsynchronised folders sharing file names (this one makes Ceres warn, too).
expect 3 "$hoikit" calibrate --images a="$tmp/a" --images b="$tmp/b" $board \
  --out "$tmp/unsync/rig.yaml" --json
no_library_noise "unsynchronised"
grep -q "views of a and b do not show the same board pose: are they paired?" "$tmp/err" ||
  { cat "$tmp/err"; fail "no diagnosis for unsynchronised views"; }
grep -q '"extrinsics_failure"' "$tmp/out" || fail "--json lacks extrinsics_failure"
[ -e "$tmp/unsync/rig.yaml" ] && fail "a rig was written from unsynchronised views"

# --out names the format: only YAML is written; anything else is refused up front.
for name in rig.json rig.xml rig; do
  expect 2 "$hoikit" calibrate --images left="$tmp/left" --images right="$tmp/right" \
    $board --out "$tmp/ext/$name"
  grep -q "calibration files are OpenCV YAML" "$tmp/err" || { cat "$tmp/err"; fail "--out $name: no clear message"; }
  [ -e "$tmp/ext" ] && fail "--out $name: something was written"
done

# Damaged files: a truncated JPEG and a PNG whose tEXt chunk has a wrong CRC.
mkdir -p "$tmp/noisy"
cp "$tmp/left/"*.jpg "$tmp/noisy/"
head -c 20000 "$data/left01.jpg" >"$tmp/noisy/left01.jpg"
{
  head -c 33 "$data/box.png"
  printf '\000\000\000\012tEXtComment\000hi\336\255\276\357'
  tail -c +34 "$data/box.png"
} >"$tmp/noisy/zz_box.png"
expect 0 "$hoikit" calibrate --images left="$tmp/noisy" $board --out "$tmp/noisy.yaml"
no_library_noise "damaged images"
grep -q "decoded with warnings.*left01.jpg: Premature end of JPEG file" "$tmp/out" ||
  { cat "$tmp/out"; fail "the truncated JPEG is not named"; }
rm -rf "$tmp"
echo "cli calibrate: ok"
