#!/bin/sh
# CLI test of option checks that the libraries make (core/check.h): the error names the
# flag as the user typed it and the rule in words ("--pad: must be at least 0 and
# finite, got -0.5"), never the options struct ("ContactOptions::pad_m") or the C++
# condition; flags named otherwise than their field (--radius-px, --model) too.
# Usage: cli_option_names_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

no_struct_names() {  # the last command's stderr speaks of flags, not of C++
  if grep -Eq '[A-Za-z]+Options::|Violated constraint|std::' "$tmp/err"; then
    fail "internal names in: $(cat "$tmp/err")"
  fi
}

expect 0 "$hoikit" simulate box --quiet --out "$tmp/box" --width 320 --height 180 \
  --steps 1 --calib-views 1
expect 2 "$hoikit" track --quiet "$tmp/box" --pad -0.5
err_has "hoikit track: error: --pad: must be at least 0 and finite, got -0.5"
no_struct_names

expect 2 "$hoikit" simulate hands-multiview --out "$tmp/mv" --cameras 0
err_has "--cameras: must be at least 2 and at most 64, got 0"
no_struct_names
expect 2 "$hoikit" simulate hands-multiview --out "$tmp/mv" --gross 2
err_has "--gross: must be at least 0 and less than 1, got 2"
no_struct_names
expect 2 "$hoikit" simulate hands-mono --out "$tmp/mono" --fit-frames 3
err_has "--fit-frames: must be at least 20, got 3"
no_struct_names
# A flag named otherwise than its field says which field it sets (option_names.h).
expect 2 "$hoikit" hands triangulate "$tmp/none" --radius-px -1
err_has "--radius-px: must be greater than 0, got -1"
no_struct_names
expect 2 "$hoikit" calibrate --quiet "$tmp/box" --model lfet=fisheye
err_has "--model: no camera 'lfet' among the cameras calibrated: left, right, top, front"
no_struct_names
echo "cli option names: ok"
