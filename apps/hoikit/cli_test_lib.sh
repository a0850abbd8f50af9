# Shared by the CLI tests (sourced): `fail MESSAGE`, `expect CODE command...`, which
# runs the command with stdout in $tmp/out and stderr in $tmp/err and fails unless it
# exits with CODE, and `err_has TEXT` (that stderr holds TEXT). The sourcing script
# sets $tmp.

fail() {
  echo "FAIL: $*"
  exit 1
}

expect() {  # expect CODE command...
  code=$1
  shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: expected exit $code, got $rc: $*"
    cat "$tmp/err"
    exit 1
  fi
}

err_has() {  # err_has TEXT: the last expect's stderr contains TEXT
  grep -q -F -- "$1" "$tmp/err" || fail "stderr lacks '$1': $(cat "$tmp/err")"
}

camera_yaml() {  # camera_yaml WIDTH HEIGHT > FILE: a pinhole camera, f = 600 px, no distortion
  cat <<YAML
%YAML:1.0
---
image_width: $1
image_height: $2
camera_model: opencv
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 600., 0., $(($1 / 2)).5, 0., 600., $(($2 / 2)).5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
YAML
}

skip_without_models() {  # skip_without_models TEXT FILE: exit 77 (skipped) when FILE, a
  # command's stderr, says TEXT (e.g. "model not found": `make models` not run)
  if grep -q -F -- "$1" "$2"; then
    echo "skipped: $1"
    exit 77
  fi
}
