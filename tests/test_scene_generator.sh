#!/usr/bin/env bash
# Regenerates the shipped scenes into a temporary directory and fails unless
# each is byte-identical to the checked-in file in scenes/; also checks that
# each file parses as JSON and that every accessor fits its bufferView and
# every bufferView fits its buffer.
# Usage: tests/test_scene_generator.sh [REPO_ROOT]   (works from any cwd)
set -euo pipefail

if [[ $# -ge 1 ]]; then
  root=$(cd -- "$1" && pwd)
else
  root=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")/.." && pwd)
fi
gen="$root/tools/gen_scenes.py"

fail() { echo "test_scene_generator: FAIL: $*" >&2; exit 1; }

[[ -f "$gen" ]] || fail "generator not found: $gen"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/vkphong_scenes.XXXXXX")
trap 'rm -rf -- "$tmp"' EXIT

python3 "$gen" "$tmp" >/dev/null || fail "generator exited non-zero"
# A second run must give the same bytes too (no hidden state, no randomness).
python3 "$gen" "$tmp/again" >/dev/null || fail "generator exited non-zero (second run)"

# Every scene the generator writes, and every scene in scenes/: the same list.
scenes=()
for f in "$tmp"/*.gltf; do [[ -f "$f" ]] && scenes+=("$(basename "$f")"); done
[[ ${#scenes[@]} -gt 0 ]] || fail "generator wrote no .gltf"
for f in "$root"/scenes/*.gltf; do
  [[ -f "$tmp/$(basename "$f")" ]] || fail "scenes/$(basename "$f") is not written by tools/gen_scenes.py"
done
for s in "${scenes[@]}"; do
  [[ -f "$root/scenes/$s" ]] || fail "checked-in scenes/$s is missing"
  cmp -s "$tmp/$s" "$tmp/again/$s" || fail "$s differs between two generator runs"
  cmp -s "$tmp/$s" "$root/scenes/$s" ||
    fail "scenes/$s is stale: it differs from 'python3 tools/gen_scenes.py' output; regenerate it"
done

python3 - "$root/scenes" "${scenes[@]}" <<'PY' || fail "structural check failed (see above)"
import base64, json, sys
COMP = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
PREFIX = "data:application/octet-stream;base64,"
bad = []
for name in sys.argv[2:]:
    path = "%s/%s" % (sys.argv[1], name)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except ValueError as e:
        bad.append("%s: not valid JSON: %s" % (name, e)); continue
    if doc.get("asset", {}).get("version") != "2.0":
        bad.append("%s: asset.version is not 2.0" % name)
    buffers = []
    for i, b in enumerate(doc.get("buffers", [])):
        uri = b.get("uri", "")
        if not uri.startswith(PREFIX):
            bad.append("%s: buffers[%d] is not an embedded base64 data URI" % (name, i))
            buffers.append(0); continue
        data = base64.b64decode(uri[len(PREFIX):], validate=True)
        if len(data) != b["byteLength"]:
            bad.append("%s: buffers[%d] decodes to %d bytes, byteLength %d"
                       % (name, i, len(data), b["byteLength"]))
        buffers.append(min(len(data), b["byteLength"]))
    views = doc.get("bufferViews", [])
    for i, v in enumerate(views):
        off = v.get("byteOffset", 0)
        if v["buffer"] >= len(buffers) or off + v["byteLength"] > buffers[v["buffer"]]:
            bad.append("%s: bufferViews[%d] does not fit its buffer" % (name, i))
        if off % 4:
            bad.append("%s: bufferViews[%d] byteOffset %d is not 4-byte aligned" % (name, i, off))
    for i, a in enumerate(doc.get("accessors", [])):
        if "bufferView" not in a:
            continue
        v = views[a["bufferView"]]
        elem = COMP[a["componentType"]] * NCOMP[a["type"]]
        stride = v.get("byteStride", elem)
        off = a.get("byteOffset", 0)
        end = off + stride * (a["count"] - 1) + elem if a["count"] else off
        if end > v["byteLength"]:
            bad.append("%s: accessors[%d] needs %d bytes, its bufferView has %d"
                       % (name, i, end, v["byteLength"]))
if bad:
    sys.stderr.write("\n".join(bad) + "\n"); sys.exit(1)
PY

echo "test_scene_generator: OK (${scenes[*]})"
