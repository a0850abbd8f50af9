#!/bin/sh
# CLI test of `hoikit mass`: on a box session of the default seed (the default
# session's object; small images to stay fast) it reproduces
# ground_truth/mass_properties.yaml exactly, and a bad configuration is refused with
# exit 3 naming the file and key. Usage: cli_mass_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

expect 0 "$hoikit" mass --help
grep -q -- "--repair-orientation" "$tmp/out" || fail "--help lacks --repair-orientation"
expect 2 "$hoikit" mass
expect 0 "$hoikit" simulate --quiet box --out "$tmp/s" --width 160 --height 90 --steps 2 \
  --calib-views 1
# The same numbers, written by the same YAML writer: byte-identical keys.
expect 0 "$hoikit" mass "$tmp/s" --out "$tmp/m.yaml"
sed -n '/^mass_kg:/,$p' "$tmp/m.yaml" >"$tmp/got"
sed -n '/^mass_kg:/,/^object_dims_m:/p' "$tmp/s/ground_truth/mass_properties.yaml" |
  sed '$d' >"$tmp/want"
[ -s "$tmp/want" ] || fail "no mass_kg in ground_truth/mass_properties.yaml"
cmp -s "$tmp/got" "$tmp/want" || { diff "$tmp/want" "$tmp/got"; fail "hoikit mass differs from the ground truth"; }
expect 0 "$hoikit" mass "$tmp/s/object.yaml" --json
grep -q '"mass_kg": 0.13222,' "$tmp/out" || fail "JSON mass: $(grep mass_kg "$tmp/out")"

# Bad configurations: exit 3, one line naming the file and the key.
bad() {  # bad EXPECTED-TEXT SED-EXPRESSION
  sed "$2" "$tmp/s/object.yaml" >"$tmp/bad.yaml"
  expect 3 "$hoikit" mass "$tmp/bad.yaml"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "not one line: $(cat "$tmp/err")"
  grep -qF "$tmp/bad.yaml: $1" "$tmp/err" || fail "expected '$1' in: $(cat "$tmp/err")"
}
bad "inserts[1].cavity: cavity 99 does not exist" "s/cavity: 3\$/cavity: 99/"
bad "inserts[1].cavity: cavity 0 already holds inserts[0]" "s/cavity: 3\$/cavity: 0/"
bad "inserts[2].material: unknown material 'unobtanium'" \
  "/cavity: 16/{n;s/mild_steel/unobtanium/}"
printf 'materials:\n   heavy: -7870\n' >"$tmp/materials.txt"
sed 's/mild_steel/heavy/' "$tmp/s/object.yaml" | cat - "$tmp/materials.txt" >"$tmp/bad.yaml"
expect 3 "$hoikit" mass "$tmp/bad.yaml"
grep -qF "$tmp/bad.yaml: materials.heavy: density -7870" "$tmp/err" ||
  fail "negative density: $(cat "$tmp/err")"
expect 3 "$hoikit" mass "$tmp/none.yaml"
rm -rf "$tmp"
echo "cli mass: ok"
