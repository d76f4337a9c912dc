#!/usr/bin/env bash
# regress masks: the golden is shading_compare.gltf, the render the same scene
# with its right-hand sphere moved up (only the right third of the image
# changes). A mask over the right third (rectangles, or a PNG whose nonzero
# pixels are ignored) makes the case pass, for idiff's figures and for FLIP;
# a mask over the left third (a change outside it) fails. The heatmap shows
# the masked pixels hatched in blue.
# usage: regress_masks_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no Vulkan device (ctest skip).
set -u
BIN=$1
ROOT=$2
TMP=$(mktemp -d)
source "$(dirname "$0")/no_device.sh"
trap '[ -n "${KEEP_TMP:-}" ] || rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; sed 's/^/  /' "$TMP/out" "$TMP/err" 2>/dev/null | tail -8 >&2; exit 1; }
if ! "$BIN" render "$ROOT/scenes/shading_compare.gltf" -o "$TMP/probe.exr" --size 16x8 >"$TMP/err" 2>&1; then
  skip_if_no_device "$TMP/err"
  die "cannot render"
fi
regress() { env -u CI -u GITHUB_ACTIONS -u CI_NODE_INDEX -u CI_NODE_TOTAL -u TEST_SHARD_INDEX -u TEST_TOTAL_SHARDS \
              -u CIRCLE_NODE_INDEX -u CIRCLE_NODE_TOTAL "$@" >"$TMP/out" 2>"$TMP/err"; }
python3 - "$ROOT/scenes/shading_compare.gltf" "$TMP/moved.gltf" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
[n for n in g["nodes"] if n.get("name") == "sphere_phong"][0]["translation"][1] += 0.3
json.dump(g, open(sys.argv[2], "w"))
PY
# The mask PNG: 32x16 RGB, columns 20..31 white (ignored), the rest black.
python3 - "$TMP/right.png" <<'PY'
import struct, sys, zlib
w, h = 32, 16
rows = b"".join(b"\0" + b"".join(b"\xff\xff\xff" if x >= 20 else b"\0\0\0" for x in range(w)) for _ in range(h))
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
PY
manifest() {  # $1: scene, then the cases' extra keys
  local scene=$1
  cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, "defaults": {"size": "32x16", "shading": "phong", "half": true},
 "cases": [
  {"name": "none", "scene": "$scene", "golden": "g.exr"},
  {"name": "right", "scene": "$scene", "golden": "g.exr", "mask": {"rects": [[20, 0, 12, 16]]}},
  {"name": "right_png", "scene": "$scene", "golden": "g.exr", "mask": {"image": "right.png"}},
  {"name": "right_flip", "scene": "$scene", "golden": "g.exr", "mask": {"rects": [[20, 0, 12, 16]]},
   "flip": {"statistic": "max", "fail": 0.01}},
  {"name": "left", "scene": "$scene", "golden": "g.exr", "mask": {"rects": [[0, 0, 12, 16]]}},
  {"name": "left_flip", "scene": "$scene", "golden": "g.exr", "mask": {"rects": [[0, 0, 12, 16]]},
   "flip": {"statistic": "max", "fail": 0.01}}]}
JSON
}
manifest "$ROOT/scenes/shading_compare.gltf"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/up" --update --only none || die "writing the golden"
manifest "$TMP/moved.gltf"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/run"
[ $? -eq 1 ] || die "the run with a moved sphere does not fail"
outcome() { python3 -c 'import json,sys; print({c["name"]: c["outcome"] for c in json.load(open(sys.argv[1]))["cases"]}[sys.argv[2]])' "$TMP/run/results.json" "$1"; }
[ "$(outcome none)" = fail ] || die "unmasked, the moved sphere does not fail: $(outcome none)"
for c in right right_png right_flip; do
  [ "$(outcome $c)" = pass ] || die "case $c: the mask over the changed region does not make it pass: $(outcome $c)"
done
for c in left left_flip; do
  [ "$(outcome $c)" = fail ] || die "case $c: a change outside the mask does not fail: $(outcome $c)"
done
echo "ok: a mask over the change passes (rects, PNG, FLIP max); the same change outside the mask fails (idiff, FLIP)"
python3 - "$TMP/run/cases/right/heatmap.png" <<'PY' || die "the heatmap does not show the mask"
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
pos, idat, ihdr = 8, b"", None
while pos < len(data):
    n, t = struct.unpack(">I4s", data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
    if t == b"IHDR": ihdr = struct.unpack(">IIBBBBB", body)
    if t == b"IDAT": idat += body
w, h, depth, ctype = ihdr[:4]
assert depth == 8 and ctype == 2, ihdr
raw, stride, prev, rows = zlib.decompress(idat), w * 3, bytearray(w * 3), []
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - 3] if i >= 3 else 0; b = prev[i]; c = prev[i - 3] if i >= 3 else 0
        p = a + b - c; pr = a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else b if abs(p - b) <= abs(p - c) else c
        line[i] = (line[i] + [0, a, b, (a + b) // 2, pr][f]) & 255
    rows.append(line); prev = line
px = lambda x, y: tuple(rows[y][3 * x:3 * x + 3])
masked = {px(x, y) for x in range(20, 32) for y in range(16)}
assert masked <= {(40, 90, 200), (20, 45, 110)}, f"masked pixels are not the blue hatching: {masked}"
assert (40, 90, 200) not in {px(x, y) for x in range(0, 20) for y in range(16)}, "hatching outside the mask"
PY
echo "ok: the heatmap shows the masked pixels hatched in blue, and only those"
manifest "$TMP/moved.gltf"
sed -i 's|"image": "right.png"|"image": "nope.png"|' "$TMP/m.json"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/bad" --only right_png
[ $? -eq 1 ] && grep -q "^error: right_png: .*mask .*nope.png" "$TMP/out" || die "a missing mask PNG is not the case's error"
sed -i 's|"rects": \[\[20, 0, 12, 16\]\]|"rects": [[20, 0, 12]]|' "$TMP/m.json"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/bad2"
[ $? -eq 2 ] && grep -q "^vkphong: error: .*cases\[1\].mask.rects\[0\]: expected \[x, y, w, h\]" "$TMP/err" || die "a bad rectangle is not a manifest error"
echo "ok: a missing mask PNG is the case's error; a malformed rectangle a manifest error (exit 2)"
