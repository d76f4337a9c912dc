#!/usr/bin/env bash
# Nothing the user owns is lost (docs/robustness.md, "Outputs"): outputs never
# overwrite inputs or replace devices, FIFOs and symlinks; one run's outputs
# are all or nothing (full disk, read-only folder, interrupts); regress --update
# stays in its folder, regress's children die with it and a hung case times
# out; the one-line contract. Everything happens in a temporary folder; device
# nodes are made there with mknod (skipped with a message if not permitted).
# usage: outputs_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 VKPHONG_BINARY REPO_ROOT" >&2
  exit 1
fi
BIN=$(realpath "$1")
ROOT=$(realpath "$2")
export VKPHONG_VALIDATION=${VKPHONG_VALIDATION:-1}
TMP=$(mktemp -d)
MOUNTS=()
cleanup() {
  for m in "${MOUNTS[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$TMP"
}
trap cleanup EXIT
source "$(dirname "$0")/cli_harness.sh"
cd "$TMP" || exit 1

# A scene with an external buffer and an external image, and no camera (so a
# successful render prints a note).
mkdir in
cp "$ROOT/scenes/default.gltf" in/default.gltf
python3 - <<'EOF'
import json, struct, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(b"\x00\xff\x80\x40")) + chunk(b"IEND", b"")
open("in/tex.png", "wb").write(png)
pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
open("in/tri.bin", "wb").write(pos + uv)
gltf = {
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "textures": [{"source": 0}], "images": [{"uri": "tex.png"}],
    "buffers": [{"uri": "tri.bin", "byteLength": 60}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional"}]}},
}
gltf["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}})
gltf["scenes"][0]["nodes"].append(1)
json.dump(gltf, open("in/tri.gltf", "w"))
EOF
cp -r in pristine
SCENE=in/tri.gltf
SMALL=(--size 32x24)
unchanged() { diff -r pristine in >/dev/null || die "$1: an input was changed"; }
is_exr() { [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' ')" = "762f3101" ]; }

run render "$SCENE" -o good.exr "${SMALL[@]}"
skip_without_device
[ $status -eq 0 ] || die "render of the test scene: exit $status"
grep -q '^vkphong: note: ' "$TMP/stderr" || die "the camera-less scene printed no note"
pass "the test scene renders (with a note)"

# ------------------------------------------------------ outputs are not inputs
for target in "-o in/tri.gltf" "-o in/tri.bin" "-o in/tex.png" "-o good.exr --png in/tri.gltf" \
              "-o good.exr --png in/tex.png" "-o in/../in/tri.bin"; do
  run render "$SCENE" $target "${SMALL[@]}"
  expect_one_error 2 "render $target"
  grep -q 'refusing to overwrite' "$TMP/stderr" || die "render $target: the error does not say why"
  unchanged "render $target"
done
ln -s in/tri.bin alias.bin
run render "$SCENE" -o alias.bin "${SMALL[@]}"
expect_one_error 2 "render -o a symlink to the buffer"
unchanged "render -o a symlink to the buffer"
BENCH=(--frames 1 --warmup 0 --no-error --shading flat --size 16x16 --quiet)
run bench "$SCENE" "${BENCH[@]}" --json in/tri.gltf
expect_one_error 2 "bench --json SCENE"
run bench "$SCENE" "${BENCH[@]}" --csv in/tri.bin
expect_one_error 2 "bench --csv BUFFER"
unchanged "bench outputs"
run diff good.exr good.exr --heatmap good.exr
expect_one_error 2 "diff --heatmap A"
is_exr good.exr || die "diff --heatmap A replaced A"
pass "outputs naming the scene, its buffer or image (also through a symlink or ..) are refused"

# ------------------------------------------------------ two outputs of one run
run render "$SCENE" -o same.exr --png same.exr "${SMALL[@]}"
expect_one_error 2 "-o same.exr --png same.exr"
run render "$SCENE" -o same.exr --png ./same.exr "${SMALL[@]}"
expect_one_error 2 "-o same.exr --png ./same.exr"
run bench "$SCENE" "${BENCH[@]}" --json same.out --csv same.out
expect_one_error 2 "--json same.out --csv same.out"
[ ! -e same.exr ] && [ ! -e same.out ] || die "colliding outputs wrote a file"
pass "two outputs naming one file are a usage error up front"

# ------------------------------------------------------ devices, FIFOs, symlinks
mkdir dev
if mknod dev/null c 1 3 2>/dev/null && mknod dev/full c 1 7 2>/dev/null; then
  run render "$SCENE" -o dev/null "${SMALL[@]}"
  [ $status -eq 0 ] || die "render -o (a null device): exit $status"
  run render "$SCENE" -o good2.exr --png dev/full "${SMALL[@]}"
  expect_one_error 1 "render --png (a full device)"
  [ ! -e good2.exr ] || die "render --png FULL-DEVICE committed the EXR"
  run bench "$SCENE" "${BENCH[@]}" --json dev/full
  expect_one_error 1 "bench --json (a full device)"
  run diff good.exr good.exr --heatmap dev/full
  expect_one_error 2 "diff --heatmap (a full device)"
  [ -c dev/null ] && [ -c dev/full ] || die "a device node was replaced"
  pass "device nodes are written to (a full one is one error line), never replaced"
else
  echo "SKIP (part): mknod not permitted here; device nodes not tested"
fi
mkfifo fifo
run render "$SCENE" -o fifo "${SMALL[@]}"
expect_one_error 1 "render -o FIFO without a reader"
grep -q 'no reader' "$TMP/stderr" || die "render -o FIFO: the error does not say why"
timeout 60 cat fifo >from-fifo &
reader=$!
run render "$SCENE" -o fifo "${SMALL[@]}"
wait $reader
[ $status -eq 0 ] || die "render -o FIFO with a reader: exit $status"
is_exr from-fifo || die "what came through the FIFO is not an EXR"
[ -p fifo ] || die "the FIFO was replaced"
pass "a FIFO is streamed to (refused without a reader), never replaced"

cp good.exr target.exr
ln -s target.exr link.exr
run render "$SCENE" -o link.exr --size 16x12
[ $status -eq 0 ] || die "render -o SYMLINK: exit $status"
[ -L link.exr ] || die "the symlink was replaced by a file"
cmp -s good.exr target.exr && die "the symlink's target was not rewritten"
ln -s nowhere.exr dangling.exr
run render "$SCENE" -o dangling.exr "${SMALL[@]}"
expect_one_error 1 "render -o DANGLING-SYMLINK"
[ -L dangling.exr ] && [ ! -e nowhere.exr ] || die "the dangling symlink was written through or replaced"
pass "a symlink is written through (kept a symlink); a dangling one is refused"

# ------------------------------------------------------ all or nothing
# A tiny file system: the EXR fits, the PNG after it does not.
mkdir small
if mount -t tmpfs -o size=64k tmpfs small 2>/dev/null; then
  MOUNTS+=("$TMP/small")
  run render "$SCENE" -o small/a.exr --png small/a.png --size 64x48
  [ $status -eq 0 ] || die "render into the small file system: exit $status"
  exr_pages=$(( ($(stat -c %s small/a.exr) + 4095) / 4096 )) png_pages=$(( ($(stat -c %s small/a.png) + 4095) / 4096 ))
  umount small
  # Room for the old pair and one page more: the new pair (at least a page
  # each) cannot both be staged beside it, whatever the images compress to;
  # one of them fails, and neither may be replaced.
  mount -t tmpfs -o size=$(( (exr_pages + png_pages + 1) * 4 ))k tmpfs small
  run render "$SCENE" -o small/a.exr --png small/a.png --size 64x48
  cp small/a.exr old.exr
  cp small/a.png old.png
  run render "$SCENE" -o small/a.exr --png small/a.png --size 64x48 --shading flat
  expect_one_error 1 "render on a full disk"
  cmp -s old.exr small/a.exr && cmp -s old.png small/a.png || die "a full disk replaced one output of the pair"
  no_leftovers small "render on a full disk"
  pass "full disk: neither the EXR nor the PNG is replaced, no temporary left"
  # Read-only: refused before rendering, one line with the reason.
  mkdir ro
  mount -t tmpfs -o ro tmpfs ro
  MOUNTS+=("$TMP/ro")
  run render "$SCENE" -o ro/a.exr "${SMALL[@]}"
  expect_one_error 1 "render -o READ-ONLY/a.exr"
  grep -q 'Read-only file system' "$TMP/stderr" || die "render -o READ-ONLY: no reason given"
  pass "a read-only folder is one error line with the reason"
else
  echo "SKIP (part): mount -t tmpfs not permitted; full disk and read-only folder not tested"
fi
# A file-size limit (SIGXFSZ is ignored by vkphong: EFBIG, one line).
cp good.exr keep.exr
# (In a command substitution: the subshell's own messages go to a pipe, which
# the limit does not cover, not to a log file past 8 KiB.)
out=$(ulimit -f 8; run render "$SCENE" -o keep.exr --size 256x192; expect_one_error 1 "render past ulimit -f" 2>&1) ||
  { echo "$out"; exit 1; }
cmp -s good.exr keep.exr || die "ulimit -f: the previous output was replaced"
no_leftovers . "render past ulimit -f"
pass "a file-size limit is one error line; the previous output stays"

# ------------------------------------------------------ interrupts
# The render blocks writing its PNG (121 KB, more than a pipe holds) into a
# FIFO nobody reads: the EXR is staged (a temporary exists) when the signal
# arrives.
interrupt() {
  local sig=$1
  rm -f big.exr; cp good.exr big.exr
  rm -f block; mkfifo block
  exec 3<>block   # a reader that never reads
  python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$BIN" render in/default.gltf -o big.exr --png block 2>/dev/null &
  local pid=$! waited=0
  while ! compgen -G ".big.exr.tmp.*" >/dev/null; do
    sleep 0.1; waited=$((waited + 1))
    [ $waited -lt 600 ] || { kill -9 $pid; die "SIG$sig: the render never staged its EXR"; }
  done
  sleep 0.2
  kill -$sig $pid
  wait $pid
  local st=$?
  exec 3>&-
  [ $st -ne 0 ] || die "SIG$sig: the render exited 0"
  no_leftovers . "render interrupted by SIG$sig"
  cmp -s good.exr big.exr || die "SIG$sig: the previous output was replaced"
  [ -p block ] || die "SIG$sig: the FIFO was replaced"
}
interrupt TERM
interrupt INT
pass "SIGTERM and SIGINT remove the temporaries; the previous output stays"

rm -f big.exr; cp good.exr big.exr
"$BIN" render in/default.gltf -o big.exr --size 2048x1536 --aov 2>/dev/null &
pid=$!
sleep 1.5
kill -9 $pid; wait $pid 2>/dev/null
is_exr big.exr && "$BIN" diff big.exr big.exr -q >/dev/null || die "SIGKILL: the previous output is not a valid EXR"
rm -f .big.exr.tmp.*  # SIGKILL cannot be caught: its temporary may stay (documented)
"$BIN" render "$SCENE" -o twice.exr --size 300x200 2>/dev/null & a=$!
"$BIN" render "$SCENE" -o twice.exr --size 300x200 --shading flat 2>/dev/null & b=$!
wait $a && wait $b || die "two renders to one output: one failed"
"$BIN" diff twice.exr twice.exr -q >/dev/null || die "two renders to one output: not a valid EXR"
no_leftovers . "two renders to one output"
pass "SIGKILL mid-write leaves the previous output valid; two renders to one output leave a valid one"

# ------------------------------------------------------ the one-line contract
run render "$SCENE" -o "" "${SMALL[@]}"
expect_one_error 2 "render -o ''"
for dup in "--size 8x8 --size 9x9" "-o x.exr" "--output x.exr" "--png a.png --png b.png"; do
  run render "$SCENE" -o x.exr $dup
  expect_one_error 2 "render ... $dup"
done
grep -q -- '--png' "$TMP/stderr" || die "a duplicate option: the error does not name it"
run bench sphere:20 "${BENCH[@]}" --sweep lights=1,2 --sweep lights=3
expect_one_error 2 "bench --sweep twice"
run regress "$ROOT/tests/goldens/manifest.json" -j 0 -o regress-j0
expect_one_error 2 "regress -j 0"
if [ -c dev/full ]; then
  run render "$SCENE" -o dev/full "${SMALL[@]}"   # the scene has no camera: a note, then the error
  expect_one_error 1 "a failing render with a note"
fi
pass "-o '', an option given twice and -j 0 are usage errors; a failing run prints one line"

# ------------------------------------------------------ regress
mkdir -p reg/sub outside
cp in/tri.gltf in/tri.bin in/tex.png reg/
echo '{}' >reg/keep.json
cat >hang.sh <<EOF
#!/bin/sh
echo \$\$ >"$TMP/hang.pid"
exec sleep 1000
EOF
chmod +x hang.sh
manifest() {  # manifest CASE_JSON: reg/m.json with one case
  printf '{"vkphong_regress": 1, "defaults": {"size": "16x12"}, "cases": [%s]}\n' "$1" >reg/m.json
}
for golden in "../outside/g.exr" "$TMP/outside/g.exr" "m.json" "tri.gltf" "tri.bin" "escape/g.exr" "sub/../../outside/g.exr"; do
  ln -sfn "$TMP/outside" reg/escape
  manifest "{\"name\": \"c1\", \"scene\": \"tri.gltf\", \"golden\": \"$golden\"}"
  cp reg/m.json m.json.before
  run regress reg/m.json --update -o regress-out
  expect_one_error 2 "regress --update, golden $golden"
  grep -q 'c1' "$TMP/stderr" || die "regress --update, golden $golden: the error does not name the case"
  cmp -s m.json.before reg/m.json || die "regress --update, golden $golden: the manifest was changed"
  [ -z "$(ls outside)" ] || die "regress --update, golden $golden: wrote outside the manifest's folder"
  cmp -s reg/tri.gltf in/tri.gltf && cmp -s reg/tri.bin in/tri.bin || die "golden $golden: an input was changed"
done
pass "regress --update keeps goldens inside the manifest's folder (../, absolute, symlink, the manifest, a scene)"
for opts in '["-o", "x.exr"]' '["--png", "p.png"]' '["--png=p.png"]' '["--output=x.exr"]'; do
  manifest "{\"name\": \"c2\", \"scene\": \"tri.gltf\", \"options\": $opts}"
  run regress reg/m.json -o regress-out
  expect_one_error 2 "regress, options $opts"
  grep -q 'c2' "$TMP/stderr" || die "regress, options $opts: the error does not name the case"
done
pass "a case's options cannot name outputs"

manifest '{"name": "c3", "scene": "tri.gltf"}'
run regress reg/m.json -o regress-out --update
[ $status -eq 0 ] && [ -f reg/c3.exr ] || die "regress --update of a plain case: exit $status"
touch plain-file
run regress reg/m.json -o plain-file/r
expect_one_error 1 "regress -o A-FILE/r"
grep -q 'Not a directory\|not a directory' "$TMP/stderr" || die "regress -o A-FILE/r: no reason given"
mkdir cases-file; touch cases-file/cases
run regress reg/m.json -o cases-file
expect_one_error 1 "regress -o OUT (OUT/cases a file)"
if [ -d ro ] && mountpoint -q ro; then
  run regress reg/m.json -o ro
  expect_one_error 1 "regress -o READ-ONLY"
  grep -q 'Read-only' "$TMP/stderr" || die "regress -o READ-ONLY: no reason given"
  run regress reg/m.json -o ro/r
  expect_one_error 1 "regress -o READ-ONLY/r"
  grep -q 'Read-only' "$TMP/stderr" || die "regress -o READ-ONLY/r: no reason given"
fi
pass "regress's filesystem errors are one line with the reason"

# The reports are all or nothing: past a 2 KiB file-size limit junit.xml fits, report.html does not.
run regress reg/m.json -o rep
sum_before=$(cat rep/junit.xml rep/report.html rep/results.json | md5sum)
out=$(ulimit -f 2; run regress reg/m.json -o rep; expect_one_error 1 "regress past ulimit -f" 2>&1) ||
  { echo "$out"; exit 1; }
[ "$(cat rep/junit.xml rep/report.html rep/results.json | md5sum)" = "$sum_before" ] || die "regress: a failed report write replaced another report"
no_leftovers rep "regress past ulimit -f"
pass "regress commits junit.xml, report.html and results.json together"

start=$(date +%s)
run regress reg/m.json -o hung --vkphong "$TMP/hang.sh" --timeout 1
[ $status -eq 1 ] || die "regress with a hung case: exit $status, expected 1"
grep -q 'timed out' "$TMP/stdout" || die "regress: the hung case is not reported as timed out"
[ $(( $(date +%s) - start )) -lt 30 ] || die "regress --timeout 1 took more than 30 s"
kill -0 "$(cat hang.pid)" 2>/dev/null && die "regress left the timed-out child running"
manifest '{"name": "c4", "scene": "tri.gltf", "timeout": 1}'
run regress reg/m.json -o hung --vkphong "$TMP/hang.sh"
grep -q 'timed out after 1 s' "$TMP/stdout" || die "the manifest's timeout was not applied"
pass "a hung case times out (--timeout, manifest \"timeout\") and is reported as an error"

rm -f hang.pid
"$BIN" regress reg/m.json -o hung --vkphong "$TMP/hang.sh" --timeout 600 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s hang.pid ] && break; sleep 0.1; done
[ -s hang.pid ] || die "regress never started its child"
kill -TERM $pid
wait $pid
child=$(cat hang.pid)
kill -0 "$child" 2>/dev/null && { kill -9 "$child"; die "SIGTERM to regress left its child running"; }
pass "SIGTERM to regress kills and reaps its children"

echo "$passed passed"
