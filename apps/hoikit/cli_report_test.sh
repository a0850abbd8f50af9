#!/bin/sh
# CLI test of `hoikit report` on a small synthetic session: the page of a tracked
# session opens in headless Chromium with every chart and the 3D view drawn and no
# script error (cli_report_browser.py, which also saves screenshots in $tmp/browser);
# a session where only `simulate` ran gets a page with its sections marked absent;
# a corrupt result file is named on stderr and in the page (exit 3), the page still
# written; a folder that does not exist is bad input. A small multi-view hands session
# (triangulated, fitted with meshes) and a hands-mono session render their sections'
# charts and the hands in the 3D view; a broken hands file is named, the rest written.
# The box page must draw the projection's 1-sigma maps and the residuals per marker
# (screenshots of both saved); an intrinsics file without the covariance and a session
# without marker_residuals.csv get those parts named absent. Exit 77 (skipped) without
# chromium. Usage: cli_report_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
here=$(dirname "$0")
rm -rf "$tmp"
mkdir -p "$tmp"
. "$here/cli_test_lib.sh"

if ! command -v chromium >/dev/null 2>&1; then
  echo "skipped: chromium not found"
  exit 77
fi

expect 0 "$hoikit" simulate --quiet box --out "$tmp/s" --width 640 --height 360 \
  --steps 2 --calib-views 6
expect 0 "$hoikit" report "$tmp/s" --out "$tmp/partial.html"
grep -q "^report: $tmp/partial.html" "$tmp/out" || fail "report did not print its page"
grep -q 'id="tracking" class="absent" data-absent="[^"]*track_summary.json not found' \
  "$tmp/partial.html" || fail "the untracked session's tracking is not marked absent"

expect 0 "$hoikit" run --quiet "$tmp/s"
expect 0 "$hoikit" report "$tmp/s"
page="$tmp/s/report.html"
[ -s "$page" ] || fail "no $page"
grep -q -E '<script[^>]* src=|<link[^>]*href=|https?://' "$page" &&
  fail "the page refers to something outside itself"
grep -q 'id="tracking" class="present"' "$page" || fail "the tracked session lacks tracking"

# A multi-view hands session, triangulated and fitted with meshes, and a hands-mono
# session (range eval's tables and the MRE chart).
expect 0 "$hoikit" simulate --quiet hands-multiview --out "$tmp/h" --rig box --frames 10 \
  --threads 2
expect 0 "$hoikit" hands triangulate --quiet "$tmp/h" --threads 2
expect 0 "$hoikit" hands fit --quiet "$tmp/h" --meshes --threads 2
expect 0 "$hoikit" report "$tmp/h"
grep -q 'data-table="hands-fit"' "$tmp/h/report.html" || fail "no hand fit figures"
expect 0 "$hoikit" simulate --quiet hands-mono --out "$tmp/m" --subjects 2 \
  --frames-per-distance 2 --distances-cm 30,60,90
expect 0 "$hoikit" report "$tmp/m"
grep -q 'data-table="ranging-mre"' "$tmp/m/report.html" || fail "no ranging table"

# The three pages in one browser: every chart drawn, the sections' own charts present,
# the hands' bones and meshes in the 3D view.
/usr/bin/python3 "$here/cli_report_browser.py" "$page" "$tmp/browser" 4 \
  --charts projection-sigma-left,projection-sigma-front,marker-rms-box,marker-rms-left \
  --shots projection-sigma-left,marker-rms-box \
  --and "$tmp/h/report.html" "$tmp/browser-hands" 4 --charts hands-mpjpe,hands-validity \
  --hands --meshes \
  --and "$tmp/m/report.html" "$tmp/browser-mono" --charts ranging-mre-distance \
  >"$tmp/browser.txt"
rc=$?
cat "$tmp/browser.txt"
[ "$rc" -eq 77 ] && exit 77
[ "$rc" -eq 0 ] || fail "a page did not render"
[ -s "$tmp/browser/scene.png" ] || fail "no screenshot of the 3D view"
[ -s "$tmp/browser-hands/scene.png" ] || fail "no screenshot of the hands' 3D view"
[ -s "$tmp/browser/projection-sigma-left.png" ] || fail "no screenshot of the 1-sigma map"
grep -q 'data-table="table-6-2-markers"' "$page" || fail "no Table 6.2 per marker"

# An intrinsics file from before the covariance was stored, and no per-marker file: the
# page says what is absent (with the corrupt file below, in one report).
sed -i '/^parameter_covariance:/,$d' "$tmp/s/results/intrinsics/right.yaml"
rm "$tmp/s/results/marker_residuals.csv"

echo "not json" >"$tmp/s/results/track_summary.json"
expect 3 "$hoikit" report "$tmp/s" --out "$tmp/corrupt.html"
err_has "$tmp/s/results/track_summary.json"
grep -q "Files that could not be read" "$tmp/corrupt.html" || fail "the page does not list it"
grep -q 'id="calibration" class="present"' "$tmp/corrupt.html" ||
  fail "the rest of the report is missing"
grep -q "right: the intrinsics&#39; covariance is absent" "$tmp/corrupt.html" ||
  fail "an intrinsics file without the covariance is not named"
grep -q 'data-chart="projection-sigma-left"' "$tmp/corrupt.html" ||
  fail "the other cameras' 1-sigma maps are missing"
grep -q 'Absent: residuals per marker: [^<]*marker_residuals.csv not found' \
  "$tmp/corrupt.html" || fail "the missing per-marker file is not named"

echo '{"frame": 1, "hands": [' >"$tmp/h/hands/keypoints3d.jsonl"
expect 3 "$hoikit" report "$tmp/h" --out "$tmp/hands-corrupt.html"
err_has "$tmp/h/hands/keypoints3d.jsonl"
grep -q 'data-table="hands-fit"' "$tmp/hands-corrupt.html" ||
  fail "the rest of the hands report is missing"

expect 3 "$hoikit" report "$tmp/none"
err_has "$tmp/none"
rm -rf "$tmp"
echo "cli report: ok"
