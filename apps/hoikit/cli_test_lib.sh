# Shared by the CLI tests (sourced): `fail MESSAGE` and `expect CODE command...`, which
# runs the command with stdout in $tmp/out and stderr in $tmp/err and fails unless it
# exits with CODE. The sourcing script sets $tmp.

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
