#!/usr/bin/env bash
# vkphong regress end to end: our own goldens (tests/goldens/manifest.json)
# must pass; then, on a small manifest of its own, missing goldens, --update,
# a failing case, shards (--shard and Bazel's variables), -j, the progress
# line, the JUnit XML, and manifest errors (exit 2).
# usage: regress_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u
BIN=$1
ROOT=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
passed=0
pass() { passed=$((passed + 1)); echo "ok: $1"; }
die() {
  echo "FAIL: $1" >&2
  [ -s "$TMP/out" ] && sed 's/^/  stdout: /' "$TMP/out" | tail -8 >&2
  [ -s "$TMP/err" ] && sed 's/^/  stderr: /' "$TMP/err" | tail -5 >&2
  exit 1
}
# regress ARGS...: sets $status; stdout and stderr in $TMP/out, $TMP/err.
regress() {
  timeout 300 "$BIN" regress "$@" >"$TMP/out" 2>"$TMP/err"
  status=$?
}
# junit_names FILE: the testcase names, sorted, one a line.
junit_names() { python3 -c 'import sys, xml.etree.ElementTree as E; print("\n".join(sorted(t.get("name") for t in E.parse(sys.argv[1]).iter("testcase"))))' "$1"; }
junit_attr() { python3 -c 'import sys, xml.etree.ElementTree as E; print(E.parse(sys.argv[1]).getroot().find("testsuite").get(sys.argv[2]))' "$1" "$2"; }

source "$(dirname "$0")/no_device.sh"
if ! "$BIN" render "$ROOT/scenes/shading_compare.gltf" -o "$TMP/probe.exr" --size 16x8 >"$TMP/err" 2>&1; then
  skip_if_no_device "$TMP/err"
  die "cannot render at all"
fi

# ---------------------------------------------------------------- our goldens
MANIFEST=$ROOT/tests/goldens/manifest.json
regress "$MANIFEST" -o "$TMP/ours" -j2
[ $status -eq 0 ] || die "our goldens: regress exit $status"
total=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["cases"]))' "$MANIFEST")
[ "$(junit_names "$TMP/ours/junit.xml" | wc -l)" -eq "$total" ] || die "our goldens: JUnit does not list all $total cases"
[ "$(junit_attr "$TMP/ours/junit.xml" failures)" = 0 ] || die "our goldens: JUnit failures"
# Cases of each asset folder are skipped (with a message) exactly when that folder is absent.
assets=${VKPHONG_ASSETS:-$ROOT/../shared/assets}
assets_next=${VKPHONG_ASSETS_NEXT:-$ROOT/../shared/assets-next}
expected_skips=0
for pair in "assets:$assets" "assets_next:$assets_next"; do
  var=${pair%%:*} dir=${pair#*:}
  n=$(grep -c "\"scene\": \"\${$var}/" "$MANIFEST" || true)
  [ "$n" -gt 0 ] || die "our goldens: no case reads \${$var}"
  if [ -d "$dir" ]; then
    pass "our goldens: the $n \${$var} cases ran ($dir)"
  else
    expected_skips=$((expected_skips + n))
    grep -q "^skipped: .*asset not found" "$TMP/out" || die "\${$var} absent: no skip message"
    pass "our goldens: $n \${$var} cases skipped (no assets at $dir)"
  fi
done
[ "$(junit_attr "$TMP/ours/junit.xml" skipped)" = "$expected_skips" ] || die "our goldens: expected $expected_skips skipped cases"
pass "our goldens: $total cases, $expected_skips skipped"
for f in report.html results.json cases/default-phong-phong/new.png cases/default-phong-phong/golden.png \
         cases/default-phong-phong/heatmap.png; do
  [ -s "$TMP/ours/$f" ] || die "our goldens: no $f"
done
pass "reports and images written"

# ---------------------------------------------------------------- a small manifest of our own
mkdir -p "$TMP/m"
cat >"$TMP/m/m.json" <<JSON
{"vkphong_regress": 1,
 "defaults": {"size": "48x24", "half": true, "thresholds": {"fail": 0.001}},
 "cases": [
  {"name": "flat", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "flat", "golden": "g/flat.exr"},
  {"name": "gouraud", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "gouraud", "golden": "g/gouraud.exr"},
  {"name": "phong", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "phong", "golden": "g/phong.exr"},
  {"name": "blinn", "scene": "$ROOT/scenes/shading_compare.gltf", "specular": "blinn", "options": ["--camera", "0"],
   "golden": "g/blinn.exr"}]}
JSON
regress "$TMP/m/m.json" -o "$TMP/r1"
[ $status -eq 1 ] || die "missing goldens: exit $status, expected 1"
[ "$(grep -c '^missing: ' "$TMP/out")" -eq 4 ] || die "missing goldens: not all 4 listed"
[ "$(junit_attr "$TMP/r1/junit.xml" failures)" = 4 ] || die "missing goldens: JUnit failures != 4"
pass "missing goldens fail (exit 1), listed"

regress "$TMP/m/m.json" -o "$TMP/r2" --update -j2
[ $status -eq 0 ] || die "--update: exit $status"
[ "$(grep -c '^updated: .*(was missing)' "$TMP/out")" -eq 4 ] || die "--update: not all 4 listed as updated"
[ -s "$TMP/m/g/phong.exr" ] || die "--update: no golden written"
regress "$TMP/m/m.json" -o "$TMP/r3" -j2
[ $status -eq 0 ] || die "after --update: exit $status"
grep -q "4 pass" "$TMP/out" || die "after --update: not 4 passes"
pass "--update writes missing goldens; the next run passes"

cp "$TMP/m/g/phong.exr" "$TMP/m/g/gouraud.exr"  # a wrong golden: Phong where Gouraud is expected
regress "$TMP/m/m.json" -o "$TMP/r4" -j2
[ $status -eq 1 ] || die "wrong golden: exit $status, expected 1"
grep -q "^fail: gouraud: FAILURE: " "$TMP/out" || die "wrong golden: gouraud not reported as failing"
[ "$(grep -c '^fail: ' "$TMP/out")" -eq 1 ] || die "wrong golden: more than one case failed"
grep -q '<failure type="fail" message="FAILURE: ' "$TMP/r4/junit.xml" || die "wrong golden: no <failure> in JUnit"
python3 - "$TMP/r4/report.html" <<'PY' || die "HTML: failing case not first"
import re, sys
order = re.findall(r'data-case="([^"]+)" data-outcome="([^"]+)"', open(sys.argv[1]).read())
assert order[0] == ("gouraud", "fail"), order
assert sorted(n for n, _ in order) == ["blinn", "flat", "gouraud", "phong"], order
PY
pass "a wrong golden fails, alone, first in the HTML report"

regress "$TMP/m/m.json" -o "$TMP/r5" --update
[ $status -eq 0 ] || die "--update of a failing case: exit $status"
[ "$(grep -c '^updated: ' "$TMP/out")" -eq 1 ] || die "--update rewrote more than the failing golden"
grep -q "^updated: .*gouraud.exr (was FAILURE: " "$TMP/out" || die "--update: the failing golden not listed"
regress "$TMP/m/m.json" -o "$TMP/r6" -j3
[ $status -eq 0 ] || die "after updating the failing golden: exit $status"
pass "--update rewrites only the failing golden, -j3 passes"

for i in 0 1 2; do
  regress "$TMP/m/m.json" -o "$TMP/s$i" --shard $i/3
  [ $status -eq 0 ] || die "--shard $i/3: exit $status"
done
cat <(junit_names "$TMP/s0/junit.xml") <(junit_names "$TMP/s1/junit.xml") <(junit_names "$TMP/s2/junit.xml") | sort >"$TMP/shards"
[ "$(cat "$TMP/shards")" = "$(printf 'blinn\nflat\ngouraud\nphong')" ] || die "shards do not partition the cases: $(tr '\n' ' ' <"$TMP/shards")"
[ "$(junit_names "$TMP/s0/junit.xml" | tr '\n' ' ')" = "blinn flat " ] || die "--shard 0/3 is not cases 0 and 3"
TEST_SHARD_INDEX=1 TEST_TOTAL_SHARDS=3 TEST_SHARD_STATUS_FILE=$TMP/shard_status regress "$TMP/m/m.json" -o "$TMP/s1env"
[ $status -eq 0 ] || die "TEST_SHARD_INDEX=1: exit $status"
[ "$(junit_names "$TMP/s1env/junit.xml")" = "$(junit_names "$TMP/s1/junit.xml")" ] || die "TEST_SHARD_INDEX/TOTAL differ from --shard"
[ -e "$TMP/shard_status" ] || die "TEST_SHARD_STATUS_FILE not touched"
pass "--shard I/N and TEST_SHARD_INDEX/TEST_TOTAL_SHARDS partition the cases"

[ ! -s "$TMP/err" ] || die "progress written to stderr that is not a terminal"
script -qec "'$BIN' regress '$TMP/m/m.json' -o '$TMP/tty' --only flat,phong" /dev/null >"$TMP/tty.txt" 2>&1
grep -q '\[2/2\] 0 failing' "$TMP/tty.txt" || die "no progress line on a terminal: $(head -c 300 "$TMP/tty.txt")"
pass "progress line on a terminal only"

echo '{"vkphong_regress": 1, "cases": [{"name": "x", "scene": "y", "shadng": "flat"}]}' >"$TMP/bad.json"
regress "$TMP/bad.json" -o "$TMP/bad"
[ $status -eq 2 ] || die "bad manifest: exit $status, expected 2"
[ "$(wc -l <"$TMP/err")" -eq 1 ] && grep -q 'cases\[0\].shadng: unknown key' "$TMP/err" || die "bad manifest: not one clear line"
regress "$TMP/m/m.json" --shard 3/3
[ $status -eq 2 ] || die "--shard 3/3: exit $status, expected 2"
pass "manifest and usage errors exit 2 with one line"

echo "$passed passed"
