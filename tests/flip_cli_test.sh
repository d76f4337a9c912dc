#!/usr/bin/env bash
# vkphong diff --metric flip and regress's "flip" thresholds, end to end:
# the JSON's "flip" block and verdict, the exit codes, the FLIP heatmap,
# PNG pairs, bad options (one line, exit 2), and a regress case decided by FLIP.
# usage: flip_cli_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u
BIN=$1
ROOT=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() {
  echo "FAIL: $1" >&2
  [ -s "$TMP/err" ] && sed 's/^/  stderr: /' "$TMP/err" | tail -5 >&2
  exit 1
}
source "$(dirname "$0")/no_device.sh"
SCENE=$ROOT/scenes/default.gltf
for m in phong gouraud; do
  if ! "$BIN" render "$SCENE" -o "$TMP/$m.exr" --png "$TMP/$m.png" --size 96x72 --shading $m 2>"$TMP/err"; then
    skip_if_no_device "$TMP/err"
    die "render $m"
  fi
done

# Identical images: every statistic 0, pass.
"$BIN" diff "$TMP/phong.exr" "$TMP/phong.exr" --metric flip --json "$TMP/same.json" >/dev/null 2>"$TMP/err" || die "identical: exit $?"
python3 - "$TMP/same.json" <<'PY' || die "identical images' JSON"
import json, sys
j = json.load(open(sys.argv[1]))
f = j["flip"]
assert j["metric"] == "flip" and j["verdict"] == "pass", j
assert f["mean"] == f["median"] == f["max"] == f["p99"] == 0, f
assert f["mode"] == "hdr" and abs(f["ppd"] - 67.0206) < 1e-3, f
PY
echo "ok: identical images"

# Gouraud against Phong: idiff fails (values differ), FLIP's mean is small but not 0;
# a fail threshold below it fails (exit 1), above it passes (exit 0).
"$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --metric flip --json - --heatmap "$TMP/heat.png" >"$TMP/j" 2>"$TMP/err"
[ $? -eq 0 ] || die "gouraud vs phong, default thresholds: expected exit 0"
mean=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); f=j["flip"]; assert j["idiff_verdict"]=="fail"; assert 0<f["median"]<=f["p99"]<=f["max"]<=1 or f["median"]==0; assert 0<f["mean"]<0.02, f; print(f["mean"])' "$TMP/j") || die "gouraud vs phong JSON"
python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(); assert d[:8]==b"\x89PNG\r\n\x1a\n"; w,h=struct.unpack(">II",d[16:24]); assert (w,h)==(96,72),(w,h)' "$TMP/heat.png" || die "FLIP heatmap: a 96x72 PNG"
"$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --metric flip --flip-fail 0.0001 -q >"$TMP/out" 2>"$TMP/err"
[ $? -eq 1 ] && grep -q '^FAILURE: FLIP mean' "$TMP/out" || die "a fail threshold under the mean ($mean): expected exit 1 and FAILURE"
"$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --metric flip --flip-statistic max --flip-warn 0 --flip-fail 1 -q >"$TMP/out" 2>"$TMP/err"
[ $? -eq 0 ] && grep -q '^WARNING: FLIP max' "$TMP/out" || die "warn on max: expected exit 0 and WARNING"
echo "ok: thresholds on the statistic"

# PNG previews: LDR-FLIP, the same as --flip-mode preview on the EXRs.
png=$("$BIN" diff "$TMP/phong.png" "$TMP/gouraud.png" --metric flip --json - | python3 -c 'import json,sys; f=json.load(sys.stdin)["flip"]; assert f["mode"]=="display"; print(f["mean"])') || die "PNG pair"
prev=$("$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --metric flip --flip-mode preview --json - | python3 -c 'import json,sys; print(json.load(sys.stdin)["flip"]["mean"])') || die "preview mode"
python3 -c "import sys; a,b=$png,$prev; assert abs(a-b)<=1e-6*max(a,1e-9), (a,b)" || die "PNG pair ($png) and preview mode ($prev) differ"
echo "ok: PNG pairs and the preview mode"

# Bad input: one line, exit 2, no output file.
for args in "--ppd 0" "--ppd x" "--flip-statistic mode" "--flip-mode ldr" "--metric psnr"; do
  "$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --metric flip $args --heatmap "$TMP/bad.png" >/dev/null 2>"$TMP/err"
  st=$?
  [ $st -eq 2 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] && grep -q '^vkphong: error: ' "$TMP/err" && [ ! -e "$TMP/bad.png" ] ||
    die "diff --metric flip $args: expected one error line and exit 2, got $st"
done
"$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.png" --metric flip >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] || die "an EXR against a PNG: expected exit 2"
"$BIN" diff "$TMP/phong.exr" "$TMP/gouraud.exr" --ppd 30 >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] || die "--ppd without --metric flip: expected exit 2"
echo "ok: bad options"

# regress: a case with "flip" thresholds is decided by FLIP (idiff would fail it).
cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1,
 "defaults": {"size": "96x72", "flip": {"fail": 0.05, "warn": 0.02}},
 "cases": [
  {"name": "loose", "scene": "$SCENE", "shading": "gouraud", "golden": "$TMP/phong.exr"},
  {"name": "strict", "scene": "$SCENE", "shading": "gouraud", "golden": "$TMP/phong.exr", "flip": {"statistic": "max", "fail": 0.001}}
 ]}
JSON
timeout 300 "$BIN" regress "$TMP/m.json" -o "$TMP/rg" >"$TMP/out" 2>"$TMP/err"
cat "$TMP/out" "$TMP/err" | grep -q "^fail: strict: FAILURE: FLIP max" || die "regress: the strict case fails on FLIP's max"
grep -q loose "$TMP/rg/junit.xml" && ! cat "$TMP/out" "$TMP/err" | grep -q "fail: loose" || die "regress: the loose case passes on FLIP"
sed -i 's/"fail": 0.001/"fail": -1/' "$TMP/m.json"
timeout 60 "$BIN" regress "$TMP/m.json" -o "$TMP/rg2" >"$TMP/out" 2>"$TMP/err"
[ $? -eq 2 ] && grep -q 'cases\[1\].flip.fail: expected a number >= 0' "$TMP/err" || die "regress: a bad flip threshold is a manifest error"
echo "ok: regress flip thresholds"
# bench --error-budget: the single models and auto timed interleaved, a frame
# of each a round (each run's frames drawn in the same rounds), the verdict by
# the rounds' ratios; Box's flat faces under the default (directional) rig
# with its n = 0 highlight constant on every face: auto picks flat everywhere,
# the same pipeline as flat's run, and says so.
BOX=${VKPHONG_ASSETS:-/work/shared/assets}/khronos/Box/Box.gltf
if [ -f "$BOX" ]; then
  timeout 120 "$BIN" bench "$BOX" --size 64x48 --frames 3 --shading flat,phong --error-budget 0.01 --json "$TMP/auto.json" \
    --quiet >"$TMP/out" 2>"$TMP/err" || die "bench --error-budget: exit $?"
  python3 - "$TMP/auto.json" <<'PY' || die "bench --error-budget's JSON"
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
assert [r["shading"] for r in runs] == ["flat", "phong", "auto"], [r["shading"] for r in runs]
assert all(len(r["gpu_ms_frames"]) == 3 for r in runs), runs
a = runs[-1]
assert a["auto_same_pipeline_as"] == "flat", a.get("auto_same_pipeline_as")
assert a["auto_verdict"].startswith(("holds: FLIP 0 <=", "fails: FLIP 0 <=")), a["auto_verdict"]
assert "the median of the rounds' ratios" in a["auto_verdict"] and "picked flat," in a["auto_verdict"], a["auto_verdict"]
assert "same pipeline as its run" in a["auto_verdict"], a["auto_verdict"]
PY
  echo "ok: bench --error-budget interleaved, auto's verdict and same pipeline"
else
  echo "skip: bench --error-budget (no $BOX; set VKPHONG_ASSETS)"
fi
echo "flip_cli: all passed"
