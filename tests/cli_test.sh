#!/usr/bin/env bash
# The command line end to end: usage and exit statuses, renders of the shipped
# scene (with the validation layer on: any message fails the render), and clean
# failures (one "vkphong: error: " line, no output, no temporary file left).
# usage: cli_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 VKPHONG_BINARY REPO_ROOT" >&2
  exit 1
fi
BIN=$1
ROOT=$2
SCENE=$ROOT/scenes/default.gltf
ASSETS=${VKPHONG_ASSETS:-$ROOT/../shared/assets}
export VKPHONG_VALIDATION=${VKPHONG_VALIDATION:-1}

TMP=$(mktemp -d)
trap 'chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"' EXIT
OUT=$TMP/out
mkdir -p "$OUT"
source "$(dirname "$0")/cli_harness.sh"

[ -x "$BIN" ] || die "not an executable: $BIN"
[ -f "$SCENE" ] || die "no scene at $SCENE"

# ---------------------------------------------------------------- usage
run --help
[ $status -eq 0 ] || die "vkphong --help: exit status $status"
grep -q '^usage: vkphong' "$TMP/stdout" || die "vkphong --help: no usage on stdout"
pass "vkphong --help"

run render --help
[ $status -eq 0 ] || die "vkphong render --help: exit status $status"
grep -q '^usage: vkphong render' "$TMP/stdout" || die "vkphong render --help: no usage on stdout"
pass "vkphong render --help"

run
[ $status -eq 2 ] || die "vkphong (no command): exit status $status, expected 2"
pass "vkphong alone exits 2"

run frobnicate
expect_one_error 2 "vkphong frobnicate"
pass "unknown command exits 2"

run render "$SCENE" -o "$OUT/x.exr" --frobnicate
expect_one_error 2 "render --frobnicate"
pass "unknown option exits 2"

for size in 0x5 abc 64x 64x0 -3x4; do
  run render "$SCENE" -o "$OUT/x.exr" --size "$size"
  expect_one_error 2 "render --size $size"
done
pass "bad --size values exit 2"

run render "$SCENE" -o "$OUT/x.exr" --shading glossy
expect_one_error 2 "render --shading glossy"
run render "$SCENE" -o "$OUT/x.exr" --specular cook-torrance
expect_one_error 2 "render --specular cook-torrance"
pass "bad --shading / --specular exit 2"

run render -o "$OUT/x.exr"
expect_one_error 2 "render without a scene"
run render "$SCENE"
expect_one_error 2 "render without -o"
pass "missing scene / -o exit 2"
[ -z "$(ls -A "$OUT")" ] || die "usage errors left files in the output directory: $(ls -A "$OUT")"

# ---------------------------------------------------------------- renders
run render "$SCENE" -o "$OUT/probe.exr" --size 64x48
skip_without_device

is_exr() { [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' \n')" = "762f3101" ]; }

for shading in flat gouraud phong; do
  run render "$SCENE" -o "$OUT/$shading.exr" --size 64x48 --shading "$shading"
  [ $status -eq 0 ] || die "render --shading $shading: exit status $status"
  [ ! -s "$TMP/stderr" ] || die "render --shading $shading: printed on stderr"
  is_exr "$OUT/$shading.exr" || die "render --shading $shading: $OUT/$shading.exr is not an EXR"
  pass "render --shading $shading"
done

# A frame the device cannot hold is refused before anything is allocated, with the
# memory it needs and the largest size that fits (issue 13: was an abort in vkBindImageMemory).
# 16384x16384 with 4 samples: a 4 GiB multisampled plane of the beauty, and 28 GiB in all.
run render "$SCENE" -o "$OUT/huge.exr" --size 16384x16384 --samples 4
expect_one_error 2 "render --size 16384x16384 --samples 4"
grep -Eq -- '--size 16384x16384 \(rgba32f, 4 samples\): .* needs (4\.0|28\.[0-9]) GiB.*the largest frame of this shape that fits is [0-9]+x[0-9]+' "$TMP/stderr" ||
  die "render --size 16384x16384 --samples 4: no memory estimate: $(cat "$TMP/stderr")"
[ ! -e "$OUT/huge.exr" ] || die "render --size 16384x16384: left an output file"
no_leftovers "$OUT" "render --size 16384x16384"
pass "a frame too large for the device: one line with the memory it needs"

run render "$SCENE" -o "$OUT/blinn.exr" --size 64x48 --specular blinn
[ $status -eq 0 ] || die "render --specular blinn: exit status $status"
[ ! -s "$TMP/stderr" ] || die "render --specular blinn: printed on stderr"
is_exr "$OUT/blinn.exr" || die "render --specular blinn: not an EXR"
pass "render --specular blinn"

run render "$SCENE" -o "$OUT/preview.exr" --size 64x48 --png "$OUT/preview.png"
[ $status -eq 0 ] || die "render --png: exit status $status"
[ ! -s "$TMP/stderr" ] || die "render --png: printed on stderr"
is_exr "$OUT/preview.exr" || die "render --png: no EXR"
sig=$(head -c 8 "$OUT/preview.png" | od -An -tx1 | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ] || die "render --png: $OUT/preview.png lacks the PNG signature (got $sig)"
pass "render --png writes a PNG"

# The format follows -o's extension: .png is the preview (PNG bytes, not EXR),
# another image format's extension is refused, --png must not be named .exr.
run render "$SCENE" -o "$OUT/only.png" --size 64x48
[ $status -eq 0 ] || die "render -o x.png: exit status $status"
sig=$(head -c 8 "$OUT/only.png" | od -An -tx1 | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ] || die "render -o x.png: not PNG bytes (got $sig)"
cmp -s "$OUT/only.png" "$OUT/preview.png" || die "render -o x.png: not the bytes --png writes for the same render"
run render "$SCENE" -o "$OUT/upper.PNG" --size 64x48
sig=$(head -c 8 "$OUT/upper.PNG" | od -An -tx1 | tr -d ' \n')
[ $status -eq 0 ] && [ "$sig" = "89504e470d0a1a0a" ] || die "render -o x.PNG: not a PNG"
for bad in "-o $OUT/x.jpg" "-o $OUT/x.tif" "-o $OUT/x.exr --png $OUT/p.exr" "-o $OUT/x.png --aov" "-o $OUT/x.png --half"; do
  run render "$SCENE" $bad --size 64x48
  expect_one_error 2 "render $bad"
done
for f in x.jpg x.tif p.exr x.png; do [ ! -e "$OUT/$f" ] || die "a refused render left $OUT/$f"; done
pass "render -o: the format follows the extension (.png preview, .exr), others refused"

# --tonemap: clamp keeps values above 1 white, neutral (the default) does not;
# the EXR is the same either way.
run render "$SCENE" -o "$OUT/tm.exr" --size 64x48 --exposure 3 --png "$OUT/neutral.png"
[ $status -eq 0 ] || die "render --exposure 3: exit status $status"
cp "$OUT/tm.exr" "$OUT/tm-neutral.exr"
run render "$SCENE" -o "$OUT/tm.exr" --size 64x48 --exposure 3 --png "$OUT/clamp.png" --tonemap clamp
[ $status -eq 0 ] || die "render --tonemap clamp: exit status $status"
run diff "$OUT/tm.exr" "$OUT/tm-neutral.exr"
[ $status -eq 0 ] || die "--tonemap changed the EXR"
! cmp -s "$OUT/neutral.png" "$OUT/clamp.png" || die "--tonemap neutral and clamp gave the same preview"
run render "$SCENE" -o "$OUT/tm.exr" --tonemap aces
expect_one_error 2 "render --tonemap aces"
pass "render --tonemap neutral|clamp: the preview only"

for option in "--aov" "--gray" "--precision fp16" "--precision fp64"; do
  run render "$SCENE" -o "$OUT/option.exr" --size 64x48 $option
  [ $status -eq 0 ] || die "render $option: exit status $status"
  [ ! -s "$TMP/stderr" ] || die "render $option: printed on stderr: $(head -1 "$TMP/stderr")"
  is_exr "$OUT/option.exr" || die "render $option: not an EXR"
  pass "render $option"
done
run render "$SCENE" -o "$OUT/x.exr" --precision fp8
[ $status -eq 2 ] || die "--precision fp8 must be a usage error"
pass "bad --precision exits 2"

# Values past the half-float range: clamped to 65504 with one warning line.
sed 's/"intensity": 1.0,/"intensity": 1e7,/' "$SCENE" >"$TMP/hdr.gltf"
grep -q '"intensity": 1e7' "$TMP/hdr.gltf" || die "could not make the HDR scene"
run render "$TMP/hdr.gltf" -o "$OUT/hdr.exr" --size 64x48 --half
[ $status -eq 0 ] || die "render --half of an HDR scene: exit status $status"
[ "$(stderr_lines)" = 1 ] && grep -q "^vkphong: warning: .*clamped to 65504" "$TMP/stderr" ||
  die "render --half of an HDR scene: expected one clamping warning, got: $(cat "$TMP/stderr")"
run render "$SCENE" -o "$OUT/ldr.exr" --size 64x48 --half
[ ! -s "$TMP/stderr" ] || die "render --half of an ordinary scene warned: $(head -1 "$TMP/stderr")"
pass "--half clamps values past 65504 with a warning, and only then"
no_leftovers "$OUT" "successful renders"

# --lights: a scene without lights and ambient gets the default rig (one note,
# vkphong:lights "default" in the header); --lights scene draws it literally
# (the old note); --lights default replaces a lit scene's lights.
exr_attribute() {  # FILE NAME: the value of a string attribute of the EXR header
  python3 - "$1" "$2" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
key = sys.argv[2].encode() + b"\0string\0"
i = data.find(key)
if i < 0: sys.exit(1)
n = struct.unpack_from("<i", data, i + len(key))[0]
print(data[i + len(key) + 4:i + len(key) + 4 + n].decode())
PY
}
python3 - "$SCENE" "$TMP/unlit.gltf" <<'PY' || die "could not make the unlit scene"
import json, sys
d = json.load(open(sys.argv[1]))
d.pop("extensions", None)
d["extensionsUsed"] = [e for e in d.get("extensionsUsed", []) if e != "KHR_lights_punctual"]
for n in d["nodes"]: n.pop("extensions", None)
for s in d["scenes"]: s.pop("extras", None)
json.dump(d, open(sys.argv[2], "w"))
PY
run render "$TMP/unlit.gltf" -o "$OUT/unlit.exr" --size 64x48
[ $status -eq 0 ] || die "render of an unlit scene: exit status $status"
[ "$(stderr_lines)" = 1 ] && grep -q "^vkphong: note: the scene has no lights: lit by vkphong's default rig" "$TMP/stderr" ||
  die "render of an unlit scene: expected one default-rig note, got: $(cat "$TMP/stderr")"
[ "$(exr_attribute "$OUT/unlit.exr" vkphong:lights)" = default ] || die "unlit scene: vkphong:lights is not \"default\""
run render "$TMP/unlit.gltf" -o "$OUT/literal.exr" --size 64x48 --lights scene
[ "$(stderr_lines)" = 1 ] && grep -q "^vkphong: note: the scene has no lights and no extras.ambient" "$TMP/stderr" ||
  die "--lights scene: expected the no-lights note, got: $(cat "$TMP/stderr")"
[ "$(exr_attribute "$OUT/literal.exr" vkphong:lights)" = scene ] || die "--lights scene: vkphong:lights is not \"scene\""
[ "$(exr_attribute "$OUT/blinn.exr" vkphong:lights)" = scene ] || die "a lit scene's vkphong:lights is not \"scene\""
run render "$SCENE" -o "$OUT/forced.exr" --size 64x48 --lights default
[ "$(stderr_lines)" = 1 ] && grep -q "^vkphong: note: --lights default: the scene's lights replaced" "$TMP/stderr" ||
  die "--lights default: expected one note, got: $(cat "$TMP/stderr")"
[ "$(exr_attribute "$OUT/forced.exr" vkphong:lights)" = default ] || die "--lights default: vkphong:lights is not \"default\""
run info "$TMP/unlit.gltf" --json
python3 -c 'import json, sys; l = json.load(open(sys.argv[1]))["lights"]; sys.exit(not (l["source"] == "default" and l["directional"] == 2))' \
  "$TMP/stdout" || die "info --json: the unlit scene's lights are not the default rig"
run info "$TMP/unlit.gltf" --lights scene
grep -q "^lights: the scene's, 0 directional" "$TMP/stdout" || die "info --lights scene: $(grep ^lights "$TMP/stdout")"
run render "$SCENE" -o "$OUT/x.exr" --lights none
expect_one_error 2 "render --lights none"
rm -f "$OUT/unlit.exr" "$OUT/literal.exr" "$OUT/forced.exr"
pass "--lights auto gives an unlit scene the default rig; scene and default force either; info and the header say which"

# ---------------------------------------------------------------- failures
FAIL=$TMP/fail
mkdir -p "$FAIL"

# expect_failed_render DESCRIPTION OUTPUT_DIR ARGS...: exit 1, one error line,
# and the output directory holds no new file and no temporary file.
expect_failed_render() {
  local what=$1 dir=$2
  shift 2
  local before=
  [ "$dir" = /proc ] || before=$(ls -A "$dir" 2>/dev/null | sort)
  run render "$@"
  expect_one_error 1 "$what"
  # /proc's listing changes with every process: check only the files vkphong could leave there.
  if [ "$dir" != /proc ]; then
    [ "$(ls -A "$dir" 2>/dev/null | sort)" = "$before" ] || die "$what: files left in $dir: $(ls -A "$dir")"
  fi
  no_leftovers "$dir" "$what"
}

expect_failed_render "missing scene file" "$FAIL" "$TMP/no-such-scene.gltf" -o "$FAIL/x.exr" --size 64x48
pass "missing scene file exits 1"

if [ -d "$ASSETS/malformed" ]; then
  n=0
  while IFS= read -r -d '' f; do
    expect_failed_render "malformed asset $f" "$FAIL" "$f" -o "$FAIL/x.exr" --size 64x48
    grep -qF "$f" "$TMP/stderr" || die "malformed asset $f: the error does not name the file"
    n=$((n + 1))
  done < <(find "$ASSETS/malformed" -name '*.gltf' -print0 -o -name '*.glb' -print0)
  [ $n -gt 0 ] || die "no malformed assets found under $ASSETS/malformed"
  pass "each malformed asset ($n) exits 1"
else
  echo "SKIP: malformed assets: $ASSETS/malformed not found (set VKPHONG_ASSETS)"
fi

# Under an address-space limit the loader cannot map lavapipe: the error says so,
# instead of sending the user to install a driver that is installed. (Not under
# ASan, whose shadow memory needs terabytes of address space.)
if [ -z "${ASAN_OPTIONS:-}" ]; then
  (ulimit -v 100000 && exec "$BIN" render "$SCENE" -o "$FAIL/x.exr" --size 64x48) >"$TMP/stdout" 2>"$TMP/stderr"
  status=$?
  expect_one_error 1 "render under ulimit -v"
  grep -q 'ulimit -v' "$TMP/stderr" || die "render under ulimit -v: the error does not name the limit"
  [ -z "$(ls -A "$FAIL")" ] || die "render under ulimit -v: files left in $FAIL"
  pass "render under ulimit -v names the limit"
else
  echo "SKIP: ulimit -v: under ASan"
fi

expect_failed_render "output in a missing directory" "$FAIL" "$SCENE" -o "$FAIL/no/such/dir/x.exr" --size 64x48
[ ! -e "$FAIL/no" ] || die "output in a missing directory: the directory was created"
pass "output in a directory that does not exist exits 1"

mkdir -p "$FAIL/adir"
expect_failed_render "output is a directory" "$FAIL" "$SCENE" -o "$FAIL/adir" --size 64x48
[ -d "$FAIL/adir" ] && [ -z "$(ls -A "$FAIL/adir")" ] || die "output is a directory: the directory changed"
pass "output path that is a directory exits 1"

if [ "$(id -u)" -ne 0 ]; then
  RO=$TMP/readonly
  mkdir -p "$RO"
  chmod a-w "$RO"
  expect_failed_render "read-only output directory" "$RO" "$SCENE" -o "$RO/x.exr" --size 64x48
  chmod u+w "$RO"
  pass "read-only output directory exits 1"
else
  # Root ignores permission bits; /proc accepts no new files even for root.
  expect_failed_render "unwritable output directory (/proc)" /proc "$SCENE" -o /proc/vkphong-cli-test.exr --size 64x48
  [ ! -e /proc/vkphong-cli-test.exr ] || die "wrote into /proc"
  pass "unwritable output directory (/proc, running as root) exits 1"
fi

# A scene too large for memory: one clear line, not an exhausted machine. A few
# hundred bytes ask for 2^27 vertices (no bufferView: zeros) -> vkphong's geometry limit.
cat >"$TMP/huge.gltf" <<'JSON'
{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"componentType": 5126, "count": 134217728, "type": "VEC3"}]}
JSON
expect_failed_render "scene too large" "$FAIL" "$TMP/huge.gltf" -o "$FAIL/x.exr" --size 64x48
grep -q "huge.gltf: accessors\[0\]: .*geometry" "$TMP/stderr" || die "scene too large: $(cat "$TMP/stderr")"
# Within the limit (2^24 vertices, 200 MB a copy) but past a 384 MiB address
# space: std::bad_alloc inside the loader, still one line.
# AddressSanitizer reserves terabytes of shadow address space at start-up, which
# ulimit -v forbids: under tools/sanitize.sh (ASAN_OPTIONS set) this check cannot run.
if [ -n "${ASAN_OPTIONS:-}" ]; then
  echo "note: skipping the ulimit -v check under AddressSanitizer"
else
  sed 's/134217728/16777216/' "$TMP/huge.gltf" >"$TMP/big.gltf"
  (ulimit -v 393216 && exec "$BIN" render "$TMP/big.gltf" -o "$FAIL/x.exr" --size 64x48) >"$TMP/stdout" 2>"$TMP/stderr"
  status=$?
  expect_one_error 1 "scene too large under ulimit -v"
  grep -q "big.gltf: the scene is too large for memory" "$TMP/stderr" || die "scene too large for memory: $(cat "$TMP/stderr")"
  pass "a scene too large for memory exits 1 with one error line"
fi

# A failed render leaves an existing output untouched.
printf 'precious\n' >"$FAIL/existing.exr"
cp "$FAIL/existing.exr" "$TMP/existing.copy"
printf '{ not json' >"$TMP/bad.gltf"
run render "$TMP/bad.gltf" -o "$FAIL/existing.exr" --size 64x48 --png "$FAIL/existing.png"
expect_one_error 1 "bad scene over an existing output"
cmp -s "$FAIL/existing.exr" "$TMP/existing.copy" || die "bad scene over an existing output: the file changed"
[ ! -e "$FAIL/existing.png" ] || die "bad scene: a PNG was written"
no_leftovers "$FAIL" "bad scene over an existing output"
pass "a failed render leaves an existing output unchanged"

# No Vulkan driver: a clean error, no hang.
before=$(ls -A "$FAIL" | sort)
VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json timeout 60 "$BIN" render "$SCENE" \
  -o "$FAIL/nodriver.exr" --size 64x48 >"$TMP/stdout" 2>"$TMP/stderr"
status=$?
[ $status -ne 124 ] || die "no Vulkan driver: hung (timeout 60 s)"
expect_one_error 1 "no Vulkan driver"
[ "$(ls -A "$FAIL" | sort)" = "$before" ] || die "no Vulkan driver: files left in $FAIL"
pass "no Vulkan driver exits 1 with one error line"

# Determinism: the EXR header records the render time, so the files differ by
# design; comparing pixel data needs an EXR reader, which the device tests have.
echo "note: determinism of pixel data is not checked here (the header holds a render time; see the device tests)"

echo "$passed passed, 0 failed"
exit 0
