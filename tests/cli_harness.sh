# Sourced by the command-line tests (cli_test.sh, bench_cli_test.sh): running
# vkphong under a timeout and checking its exit the same way. The caller sets
# BIN (the binary) and TMP (a scratch directory it removes), and may set
# RUN_TIMEOUT (seconds, default 120).
passed=0

pass() { passed=$((passed + 1)); echo "ok: $1"; }
die() {
  echo "FAIL: $1" >&2
  if [ -s "$TMP/stderr" ]; then sed 's/^/  stderr: /' "$TMP/stderr" | head -5 >&2; fi
  echo "$passed passed, 1 failed"
  exit 1
}

# run ARGS...: runs vkphong under a timeout; sets $status, stdout/stderr in files.
run() {
  timeout "${RUN_TIMEOUT:-120}" "$BIN" "$@" >"$TMP/stdout" 2>"$TMP/stderr"
  status=$?
  if [ $status -eq 124 ]; then die "timed out: vkphong $*"; fi
}

stderr_lines() { wc -l <"$TMP/stderr" | tr -d ' '; }

# expect_one_error STATUS DESCRIPTION: exit status and exactly one error line.
expect_one_error() {
  local want=$1 what=$2
  [ "$status" -eq "$want" ] || die "$what: exit status $status, expected $want"
  [ "$(stderr_lines)" -eq 1 ] || die "$what: expected exactly one stderr line, got $(stderr_lines)"
  grep -q '^vkphong: error: ' "$TMP/stderr" || die "$what: stderr does not start with 'vkphong: error: '"
}

# no_leftovers DIR DESCRIPTION: no temporary file (.*.tmp.*) in DIR.
no_leftovers() {
  local dir=$1 what=$2
  if compgen -G "$dir/.*.tmp.*" >/dev/null; then die "$what: temporary file left in $dir"; fi
}

source "$(dirname "${BASH_SOURCE[0]}")/no_device.sh"
# skip_without_device: after a first device command failed, exit 77 (ctest's
# skip) when the reason is that there is no usable Vulkan device.
skip_without_device() {
  if [ $status -ne 0 ]; then skip_if_no_device "$TMP/stderr"; fi
}
