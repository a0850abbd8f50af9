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
