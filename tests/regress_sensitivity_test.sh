#!/usr/bin/env bash
# The thresholds of tests/goldens/manifest.json catch real regressions and not
# the noise. Perturbed copies of scenes/default.gltf (tests/goldens/perturb.py)
# are rendered against the committed goldens with the manifest's own
# defaults and thresholds:
#   must fail: specular exponent +1 %, the light moved by 1 % of the scene size,
#              one mesh's normals flipped, Gouraud and Phong swapped;
#   must pass: the unperturbed scene with LP_NUM_THREADS=1 (the goldens use the
#              default thread count), exponent +0.001 %, light moved by 1e-6.
# Prints each case's figures (the table in docs/regression.md).
# usage: regress_sensitivity_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: as expected; 1: a perturbation passed or the noise failed; 77: no device.
set -u
BIN=$1
ROOT=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; exit 1; }
source "$(dirname "$0")/no_device.sh"
if ! "$BIN" render "$ROOT/scenes/default.gltf" -o "$TMP/probe.exr" --size 16x8 >"$TMP/err" 2>&1; then
  skip_if_no_device "$TMP/err"
  die "cannot render: $(head -1 "$TMP/err")"
fi
P=$ROOT/tests/goldens/perturb.py
S=$ROOT/scenes/default.gltf
python3 "$P" exponent 0.01 "$S" "$TMP/exponent.gltf" || die "perturb exponent"
python3 "$P" light 0.01 "$S" "$TMP/light.gltf" || die "perturb light"
python3 "$P" normals 0 "$S" "$TMP/normals.gltf" || die "perturb normals"
python3 "$P" exponent 0.00001 "$S" "$TMP/exponent-jitter.gltf" || die "perturb exponent jitter"
python3 "$P" light 0.000001 "$S" "$TMP/light-jitter.gltf" || die "perturb light jitter"

# manifest NAME CASES...: each case "name:scene:shading:golden-case"; defaults from our manifest.
manifest() {
  python3 - "$ROOT/tests/goldens/manifest.json" "$TMP/$1.json" "${@:2}" <<'PY'
import json, os, sys
ours = json.load(open(sys.argv[1]))
goldens = os.path.dirname(os.path.abspath(sys.argv[1]))
cases = []
for spec in sys.argv[3:]:
    name, scene, shading, golden = spec.split(":")
    g = next(c for c in ours["cases"] if c["name"] == golden)
    cases.append({"name": name, "scene": scene, "shading": shading, "specular": g["specular"],
                  "golden": os.path.join(goldens, g["golden"])})
json.dump({"vkphong_regress": 1, "defaults": ours["defaults"], "cases": cases}, open(sys.argv[2], "w"), indent=1)
PY
}
# figures DIR: one line per case.
figures() {
  python3 - "$1/results.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["cases"]:
    f = r.get("figures")
    if not f:
        print("  %-22s %-7s %s" % (r["name"], r["outcome"], r["message"])); continue
    print("  %-22s %-7s max %-10.4g at (%d, %d)  %5d px (%6.3f%%) over fail %g   rms %.3g  psnr %s" % (
        r["name"], r["outcome"], float("inf") if f["max_error"] is None else f["max_error"], f["max_pixel"]["x"], f["max_pixel"]["y"],
        f["fail_pixels"], f["fail_pixel_percent"], f["thresholds"]["fail"], f["rms_error"],
        "inf" if f["psnr"] is None else "%.1f dB" % f["psnr"]))
PY
}
outcomes() { python3 -c 'import json,sys; print(" ".join(sorted(set(r["outcome"] for r in json.load(open(sys.argv[1]))["cases"]))))' "$1/results.json"; }

manifest perturbed \
  "exponent-phong:$TMP/exponent.gltf:phong:default-phong-phong" \
  "exponent-gouraud:$TMP/exponent.gltf:gouraud:default-gouraud-phong" \
  "light-phong:$TMP/light.gltf:phong:default-phong-phong" \
  "light-gouraud:$TMP/light.gltf:gouraud:default-gouraud-phong" \
  "normals-phong:$TMP/normals.gltf:phong:default-phong-phong" \
  "normals-gouraud:$TMP/normals.gltf:gouraud:default-gouraud-phong" \
  "swap-phong-as-gouraud:$S:gouraud:default-phong-phong" \
  "swap-gouraud-as-phong:$S:phong:default-gouraud-phong"
manifest noise \
  "threads1-phong:$S:phong:default-phong-phong" \
  "threads1-gouraud:$S:gouraud:default-gouraud-phong" \
  "threads1-flat:$S:flat:default-flat-phong" \
  "exp-jitter-phong:$TMP/exponent-jitter.gltf:phong:default-phong-phong" \
  "light-jitter-phong:$TMP/light-jitter.gltf:phong:default-phong-phong"

timeout 300 "$BIN" regress "$TMP/perturbed.json" -o "$TMP/p" -j2 >"$TMP/out" 2>"$TMP/err"
status=$?
echo "perturbations (each must fail):"
figures "$TMP/p"
[ $status -eq 1 ] || die "perturbed: regress exit $status, expected 1: $(tail -2 "$TMP/err")"
[ "$(outcomes "$TMP/p")" = "fail" ] || die "perturbed: not every case failed: $(outcomes "$TMP/p")"

LP_NUM_THREADS=1 timeout 300 "$BIN" regress "$TMP/noise.json" -o "$TMP/n" -j2 >"$TMP/out" 2>"$TMP/err"
status=$?
echo "noise (each must pass; LP_NUM_THREADS=1):"
figures "$TMP/n"
[ $status -eq 0 ] || die "noise: regress exit $status, expected 0"
[ "$(outcomes "$TMP/n")" = "pass" ] || die "noise: not every case passed: $(outcomes "$TMP/n")"
echo "ok: 8 perturbations fail, 5 noise cases pass"
