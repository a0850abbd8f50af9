#!/bin/sh
# CLI test of `hoikit hands fit --object` on a short synthetic box session whose right
# hand holds a sphere (simulate hands-multiview --held-object-radius): the penetration
# volume with the penetration term (Eq. 11) is a small fraction of that without it, the
# JSON has penetration_mm3, contact_fraction and the fingertip contact figures; an object mesh that is not closed is
# bad input naming the file, --object without --object-poses a usage error.
# Usage: cli_hands_fit_object_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

"$hoikit" simulate hands-multiview --out "$tmp/s" --rig box --frames 12 \
  --held-object-radius 0.03 >/dev/null || fail "simulate hands-multiview"
test -s "$tmp/s/object/object.ply" || fail "no object mesh written"
test -s "$tmp/s/object/poses.csv" || fail "no object poses written"
object="--object $tmp/s/object/object.ply --object-poses $tmp/s/object/poses.csv"
# shellcheck disable=SC2086
expect 0 "$hoikit" hands fit "$tmp/s" --json $object
cp "$tmp/out" "$tmp/with.json"
# shellcheck disable=SC2086
expect 0 "$hoikit" hands fit "$tmp/s" --json $object --no-penetration
cp "$tmp/out" "$tmp/without.json"
value() { grep -m 1 "\"$2\"" "$1" | sed 's/.*: *\([0-9.e+-]*\).*/\1/'; }
with=$(value "$tmp/with.json" penetration_mm3)
without=$(value "$tmp/without.json" penetration_mm3)
contact=$(value "$tmp/with.json" contact_fraction)
awk -v a="$with" -v b="$without" 'BEGIN { exit !(b > 0 && a <= 0.1 * b) }' ||
  fail "penetration $with mm^3 with Eq. 11 is not at most 10 % of $without mm^3"
awk -v c="$contact" 'BEGIN { exit !(c > 0.5 && c <= 1) }' ||
  fail "contact fraction $contact"
for key in contact_fingertips contact_fingertip_max_mm contact_fingertip_median_mm \
  contact_fingertip_fraction contact_fingertip_excess_max_mm; do
  grep -q "\"$key\"" "$tmp/with.json" || fail "no $key in the JSON"
done

# An open mesh: the object's PLY without its last face.
awk 'BEGIN { faces = 0 } /^element face/ { n = $3; $3 = n - 1 } { print }' \
  "$tmp/s/object/object.ply" | sed '$d' >"$tmp/open.ply"
expect 3 "$hoikit" hands fit "$tmp/s" --object "$tmp/open.ply" \
  --object-poses "$tmp/s/object/poses.csv"
err_has "open.ply"
err_has "not closed"
expect 2 "$hoikit" hands fit "$tmp/s" --object "$tmp/s/object/object.ply"
err_has "--object-poses"
echo "cli hands fit object: ok"
