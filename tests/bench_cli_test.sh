#!/usr/bin/env bash
# vkphong bench end to end, kept small (64x48, a few frames): the JSON and CSV
# are written, parse, and carry docs/bench.md's keys; --color-format and
# --samples are accepted and recorded; bad values are one "vkphong: error: "
# line with no output file; tiny size= and samples= sweeps run.
# usage: bench_cli_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 VKPHONG_BINARY REPO_ROOT" >&2
  exit 1
fi
BIN=$1
export VKPHONG_VALIDATION=${VKPHONG_VALIDATION:-1}

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
RUN_TIMEOUT=60
source "$(dirname "$0")/cli_harness.sh"
# One error line, and neither output file nor a temporary one written.
expect_one_error_no_output() {
  expect_one_error "$@"
  [ ! -e "$TMP/bad.json" ] && [ ! -e "$TMP/bad.csv" ] || die "$2: an output file was written"
  no_leftovers "$TMP" "$2"
}

SMALL=(--size 64x48 --frames 2 --warmup 1 --quiet)

# ---------------------------------------------------------------- JSON and CSV
run bench sphere:200 --shading gouraud,phong "${SMALL[@]}" --json "$TMP/a.json" --csv "$TMP/a.csv"
skip_without_device
[ $status -eq 0 ] || die "bench sphere:200: exit status $status"

# check_json FILE RUNS COLOR_FORMAT MSAA [SWEEP]: keys of docs/bench.md, values.
check_json() {
  python3 - "$@" <<'PY' || die "JSON check of $1"
import json, math, sys
path, runs, fmt, msaa = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
sweep = sys.argv[5] if len(sys.argv) > 5 else None
j = json.load(open(path))
for k in ("device", "driver", "vkphong_version", "runs", "fits", "lp_num_threads"):
    assert k in j, "top-level key " + k
assert len(j["runs"]) == runs, "%d runs, expected %d" % (len(j["runs"]), runs)
keys = ("scene shading specular precision width height vertices triangles lights covered_pixels frames "
        "gpu_ms cpu_ms gpu_ms_frames cpu_ms_frames vs_invocations fs_invocations primitives input_vertices "
        "clipping_invocations clipping_primitives statistics vertex_cache_optimised bytes_written "
        "flops_estimate sweep error errors color_format msaa_samples render_area per_draw_values").split()
for r in j["runs"]:
    for k in keys:
        assert k in r, "run key " + k
    for s in ("median", "min", "max"):
        assert math.isfinite(r["gpu_ms"][s]) and r["gpu_ms"][s] > 0, "gpu_ms." + s
    assert len(r["gpu_ms_frames"]) == r["frames"] == 2
    assert r["color_format"] == fmt and r["msaa_samples"] == msaa, (r["color_format"], r["msaa_samples"])
    # The sphere has one material: the bench bakes its values into flat's, Gouraud's
    # and Phong's pipelines (the others read uniforms).
    baked = r["shading"] in ("flat", "gouraud", "phong")
    assert r["per_draw_values"] == ("baked constants" if baked else "uniform loads"), r
    # Colour (+ the MSAA images) once, D32 depth per sample. The opaque sphere's
    # beauty is 3 planes (alpha in R's sign) with one sample, 4 with MSAA.
    px = r["width"] * r["height"]
    cb = (4 if fmt == "rgba32f" else 2) * (3 if msaa == 1 else 4)
    want = px * cb * (1 + (msaa if msaa > 1 else 0)) + px * 4 * msaa
    assert r["bytes_written"] == want, (r["bytes_written"], want)
    assert r["covered_pixels"] > 0
    if sweep:
        assert r["sweep"]["name"] == sweep, r["sweep"]
    else:
        assert r["sweep"] is None
        assert r["error"]["reference"] == "exact-sphere" and math.isfinite(r["error"]["rmse"])
PY
}
check_json "$TMP/a.json" 2 rgba32f 1
python3 - "$TMP/a.csv" <<'PY' || die "CSV check"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2, len(rows)
for k in ("scene", "shading", "gpu_ms_median", "fs_invocations", "rmse", "color_format", "msaa_samples",
          "per_draw_values"):
    assert k in rows[0], k
assert rows[0]["color_format"] == "rgba32f" and rows[0]["msaa_samples"] == "1"
float(rows[0]["gpu_ms_median"]); float(rows[0]["rmse"])
PY
pass "JSON and CSV written with the documented keys"

# ---------------------------------------------------------------- the knobs
run bench sphere:200 --shading phong "${SMALL[@]}" --color-format rgba16f --samples 4 --json "$TMP/b.json"
[ $status -eq 0 ] || die "bench --color-format rgba16f --samples 4: exit status $status"
check_json "$TMP/b.json" 1 rgba16f 4
pass "--color-format rgba16f --samples 4 recorded"

run bench sphere:200 "${SMALL[@]}" --color-format rgba8 --json "$TMP/bad.json" --csv "$TMP/bad.csv"
expect_one_error_no_output 2 "--color-format rgba8"
run bench sphere:200 "${SMALL[@]}" --samples 3 --json "$TMP/bad.json"
expect_one_error_no_output 2 "--samples 3"
run bench sphere:200 "${SMALL[@]}" --samples 0 --json "$TMP/bad.json"
expect_one_error_no_output 2 "--samples 0"
# A power of two lavapipe cannot render with (it offers 1 and 4): a device error.
run bench sphere:200 "${SMALL[@]}" --samples 64 --json "$TMP/bad.json" --csv "$TMP/bad.csv"
expect_one_error_no_output 1 "--samples 64"
grep -q -- '--samples 64' "$TMP/stderr" || die "--samples 64: the error does not name the option"
# reduced-normals' compute passes write rgba32f single-sample attachments: either knob is refused.
run bench sphere:200 --shading reduced-normals "${SMALL[@]}" --samples 4 --json "$TMP/bad.json"
expect_one_error_no_output 2 "reduced-normals --samples 4"
run bench sphere:200 --shading reduced-normals "${SMALL[@]}" --color-format rgba16f --json "$TMP/bad.json"
expect_one_error_no_output 2 "reduced-normals --color-format rgba16f"
pass "bad --color-format / --samples refused, no output"
# A procedural scene's triangle count out of range: the range, not "cannot read the file".
for spec in sphere:0 sphere:999999999 sphere:-5 sphere:abc; do
  run bench "$spec" "${SMALL[@]}" --json "$TMP/bad.json"
  expect_one_error_no_output 2 "bench $spec"
  grep -q "a procedural scene (sphere\[:T\]) takes T from 1 to" "$TMP/stderr" ||
    die "bench $spec: the error does not give the triangle range: $(cat "$TMP/stderr")"
done
pass "procedural scenes out of range: one line naming the triangle range"

# ---------------------------------------------------------------- tiny sweeps
run bench sphere:200 --shading gouraud "${SMALL[@]}" --no-error --sweep size=32x24,64x48 --json "$TMP/size.json"
[ $status -eq 0 ] || die "--sweep size: exit status $status"
python3 - "$TMP/size.json" <<'PY' || die "--sweep size JSON"
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
assert [(r["width"], r["height"]) for r in runs] == [(32, 24), (64, 48)], runs
assert [r["sweep"] for r in runs] == [{"name": "size", "value": "32x24"}, {"name": "size", "value": "64x48"}]
assert runs[0]["covered_pixels"] < runs[1]["covered_pixels"]
PY
run bench sphere:200 --shading phong "${SMALL[@]}" --sweep samples=1,4 --json "$TMP/samples.json"
[ $status -eq 0 ] || die "--sweep samples: exit status $status"
check_json "$TMP/samples.json" 2 rgba32f 1 samples
python3 - "$TMP/samples.json" <<'PY' || die "--sweep samples JSON"
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
assert [r["lights"] for r in runs] == [1, 4], [r["lights"] for r in runs]
assert [r["sweep"]["value"] for r in runs] == ["1", "4"]
PY
pass "--sweep size=... and --sweep samples=... run"

echo "$passed passed"
