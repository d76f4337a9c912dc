# Sourced by the regress and report tests (regress_ci, regress_github,
# regress_devices, report_chromium, report_views_chromium): their common
# preamble. Sets BIN and ROOT from the arguments (VKPHONG_BINARY REPO_ROOT),
# TMP (removed on exit unless KEEP_TMP is set; KEEP_SHOT=FILE keeps
# $TMP/shot.png), and defines:
#   die MESSAGE        FAIL on stderr with the last lines of $TMP/err, exit 1
#   require_device     exit 77 (ctest's skip) when there is no usable Vulkan
#                      device, 1 when a render fails for another reason
#   require_chromium   exit 77 without chromium; sets CHROMIUM
#   run_chromium ARGS  headless chromium, its log in $TMP/chromium.log
#   regress ENV=V... BIN ARGS...
#                      a command with every CI variable regress reads unset
#                      but those given; stdout in $TMP/out, stderr in $TMP/err
#   junit_names FILE   the testcase names of a JUnit file, sorted, on one line
BIN=$1
ROOT=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap '[ -n "${KEEP_SHOT:-}" ] && [ -e "$TMP/shot.png" ] && cp "$TMP/shot.png" "$KEEP_SHOT"; [ -n "${KEEP_TMP:-}" ] || rm -rf "$TMP"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/no_device.sh"

die() { echo "FAIL: $1" >&2; [ -s "$TMP/err" ] && sed 's/^/  /' "$TMP/err" | tail -5 >&2; exit 1; }

require_device() {
  mkdir -p "$TMP/probe"
  if ! "$BIN" render "$ROOT/scenes/shading_compare.gltf" -o "$TMP/probe/probe.exr" --size 16x8 >"$TMP/err" 2>&1; then
    skip_if_no_device "$TMP/err"
    die "cannot render"
  fi
}

require_chromium() {
  CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
  [ -n "$CHROMIUM" ] || { echo "SKIP: chromium not installed (tools/setup.sh installs Debian's chromium)"; exit 77; }
}

run_chromium() {
  timeout 90 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d -p "$TMP")" --allow-file-access-from-files "$@" 2>>"$TMP/chromium.log"
}

regress() {
  env -u GITHUB_ACTIONS -u GITHUB_STEP_SUMMARY -u CI -u CI_NODE_INDEX -u CI_NODE_TOTAL -u TEST_SHARD_INDEX \
      -u TEST_TOTAL_SHARDS -u CIRCLE_NODE_INDEX -u CIRCLE_NODE_TOTAL -u VKPHONG_REGRESS_DEVICE -u VKPHONG_ASSETS \
      "$@" >"$TMP/out" 2>"$TMP/err"
}

junit_names() {
  python3 -c 'import sys, xml.etree.ElementTree as E; print(" ".join(sorted(t.get("name") for t in E.parse(sys.argv[1]).iter("testcase"))))' "$1"
}
