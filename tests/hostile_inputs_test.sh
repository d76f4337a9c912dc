#!/usr/bin/env bash
# Inputs that are not the user's (docs/robustness.md, "Inputs that are not
# yours"): a manifest from a pull request, a shard folder from another CI job,
# an output folder committed with links in it, FIFOs where files belong. Each
# section is one defect of issue 28 and fails on the build before its fix.
# Everything happens in a temporary folder: its own manifests, shard folders,
# links and FIFOs; bind mounts and chattr only as root (skipped with a message
# otherwise).
# usage: hostile_inputs_test.sh VKPHONG_BINARY REPO_ROOT
# HOSTILE_SECTIONS=2,5 runs only those sections (to see one fail on an older build).
# Exit 0: all passed; 1: the first failure; 77: no Vulkan device (ctest skip).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 VKPHONG_BINARY REPO_ROOT" >&2
  exit 1
fi
BIN=$(realpath "$1")
ROOT=$(realpath "$2")
export VKPHONG_VALIDATION=${VKPHONG_VALIDATION:-1}
unset TEST_SHARD_INDEX TEST_TOTAL_SHARDS CI_NODE_INDEX CI_NODE_TOTAL CIRCLE_NODE_INDEX CIRCLE_NODE_TOTAL TEST_SHARD_STATUS_FILE
TMP=$(mktemp -d)
MOUNTS=()
IMMUTABLE=()
cleanup() {
  for f in "${IMMUTABLE[@]}"; do chattr -i "$f" 2>/dev/null; done
  for m in "${MOUNTS[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$TMP"
}
trap cleanup EXIT
source "$(dirname "$0")/cli_harness.sh"
RUN_TIMEOUT=${RUN_TIMEOUT:-60}
cd "$TMP" || exit 1

cp "$ROOT/scenes/default.gltf" scene.gltf
SMALL=(--size 16x12)
is_exr() { [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' ')" = "762f3101" ]; }
is_png() { [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' ')" = "89504e47" ]; }
# manifest FILE CASES_JSON: a manifest of small cases.
manifest() { printf '{"vkphong_regress": 1, "defaults": {"size": "16x12"}, "cases": [%s]}\n' "$2" >"$1"; }
# well_formed FILE: parses as XML.
well_formed() { python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' "$1" 2>/dev/null; }

section() { [ -z "${HOSTILE_SECTIONS:-}" ] || [[ ",$HOSTILE_SECTIONS," == *",$1,"* ]]; }

run render scene.gltf -o probe.exr "${SMALL[@]}"
skip_without_device
[ $status -eq 0 ] || die "render of the test scene: exit $status"

# ------------------------------------------------------ 1: a scene that reads as an option
if section 1; then
mkdir -p m1/a/b
echo precious >victim.png
cp scene.gltf ./--png=
manifest m1/a/b/m.json "{\"name\": \"c\", \"scene\": \"../../../--png=$TMP/victim.png\", \"options\": [\"$TMP/scene.gltf\"]}"
run regress m1/a/b/m.json -o m1/out --update
[ "$(cat victim.png)" = precious ] || die "1: a manifest's scene \"../../../--png=FILE\" replaced FILE"
[ $status -ne 0 ] || die "1: a scene resolving to --png=FILE passed (exit 0)"
manifest m1/m.json '{"name": "c", "scene": "--png=x.png", "options": ["scene.gltf"]}'
run regress m1/m.json -o m1/out
expect_one_error 2 "1: a scene starting with '-'"
grep -q "cases\[0\].scene" "$TMP/stderr" || die "1: the error does not name cases[0].scene"
pass "1: a manifest's scene is never read as an option; one starting with '-' is refused"
fi

# ------------------------------------------------------ 2: all or nothing when a rename fails at commit
if section 2; then
# can_pin FILE: makes FILE unreplaceable (chattr +i), remembered for cleanup.
can_pin() { chattr +i "$1" 2>/dev/null && IMMUTABLE+=("$TMP/$1"); }
mkdir t2
run render scene.gltf -o t2/a.exr --png t2/b.png "${SMALL[@]}"
cp t2/a.exr t2/a.before
echo other >t2/src
if mount --bind t2/src t2/b.png 2>/dev/null; then
  MOUNTS+=("$TMP/t2/b.png")
  run render scene.gltf -o t2/a.exr --png t2/b.png --size 20x12 --shading flat
  expect_one_error 1 "2: render --png BIND-MOUNTED"
  cmp -s t2/a.exr t2/a.before || die "2: --png a bind-mounted file: the EXR was replaced all the same"
  umount t2/b.png
  no_leftovers t2 "2: render --png BIND-MOUNTED"
else
  echo "SKIP (part): mount --bind not permitted; a bind-mounted output not tested"
fi
if can_pin t2/b.png; then
  run render scene.gltf -o t2/a.exr --png t2/b.png --size 20x12 --shading flat
  expect_one_error 1 "2: render --png IMMUTABLE"
  cmp -s t2/a.exr t2/a.before || die "2: --png an immutable file: the EXR was replaced all the same"
  no_leftovers t2 "2: render --png IMMUTABLE"
  # regress --update: two missing goldens... one of them pinned (an old file that is not this render).
  manifest t2/m.json '{"name": "g1", "scene": "../scene.gltf"}, {"name": "g2", "scene": "../scene.gltf", "shading": "flat"}'
  cp probe.exr t2/g2.exr
  manifest t2/m-small.json '{"name": "g2", "scene": "../scene.gltf", "size": "8x8", "golden": "g2.exr"}'
  run regress t2/m-small.json -o t2/out0 --update
  cp t2/g2.exr t2/g2.before
  can_pin t2/g2.exr
  run regress t2/m.json -o t2/out --update
  expect_one_error 1 "2: regress --update with an immutable golden"
  [ ! -e t2/g1.exr ] || die "2: regress --update with one golden immutable wrote the other"
  [ ! -e t2/out/report.html ] || die "2: regress --update with one golden immutable committed the reports"
  no_leftovers t2 "2: regress --update with an immutable golden"
  chattr -i t2/g2.exr
  run regress t2/m.json -o t2/out --update
  [ $status -eq 0 ] || die "2: regress --update: exit $status"
  grep -q "^updated: t2/g1.exr" "$TMP/stdout" && grep -q "^updated: t2/g2.exr" "$TMP/stdout" || die "2: --update does not list what it wrote"
else
  echo "SKIP (part): chattr +i not permitted; immutable outputs not tested"
fi
pass "2: a file that cannot be replaced at commit (bind mount, chattr +i) leaves every output as it was"
fi

# ------------------------------------------------------ 3: links planted inside OUT are replaced, never followed
if section 3; then
mkdir -p m3/outside/d m3/out/cases/c m3/out/cases
manifest m3/m.json '{"name": "c", "scene": "../scene.gltf"}, {"name": "d", "scene": "../scene.gltf", "shading": "flat"}'
run regress m3/m.json -o m3/goldens --update
for f in new.png golden.png heatmap.png; do echo "keep $f" >m3/outside/$f; ln -sfn "$TMP/m3/outside/$f" m3/out/cases/c/$f; done
echo "keep exr" >m3/outside/d/new.exr
echo "keep log" >m3/outside/d/render.log
ln -sfn "$TMP/m3/outside/d" m3/out/cases/d
echo "keep report" >m3/outside/report.html
ln -sfn "$TMP/m3/outside/report.html" m3/out/report.html
cp scene.gltf m3/buffer.bin
ln m3/buffer.bin m3/out/cases/c/render.log
run regress m3/m.json -o m3/out
[ $status -eq 0 ] || die "3: regress into an OUT with planted links: exit $status"
for f in new.png golden.png heatmap.png; do
  [ "$(cat m3/outside/$f)" = "keep $f" ] || die "3: OUT/cases/c/$f, a symlink out of OUT, was written through"
  [ ! -L m3/out/cases/c/$f ] && is_png m3/out/cases/c/$f || die "3: OUT/cases/c/$f is not a new PNG"
done
[ "$(cat m3/outside/d/new.exr)" = "keep exr" ] && [ "$(cat m3/outside/d/render.log)" = "keep log" ] ||
  die "3: OUT/cases/d, a symlink to a folder outside, was followed"
[ ! -L m3/out/cases/d ] && [ -d m3/out/cases/d ] || die "3: OUT/cases/d is not a real folder now"
[ "$(cat m3/outside/report.html)" = "keep report" ] || die "3: OUT/report.html, a symlink, was written through"
cmp -s scene.gltf m3/buffer.bin || die "3: OUT/cases/c/render.log, a hard link to a file, emptied that file"
pass "3: symlinks and hard links planted in OUT (case files, a case folder, the report, render.log) are replaced"
fi

# ------------------------------------------------------ 9: a golden that is a case's working file
if section 9; then
mkdir -p m9/out/cases/bad
manifest m9/m.json '{"name": "bad", "scene": "../scene.gltf", "golden": "out/cases/bad/new.exr"}'
cp probe.exr m9/out/cases/bad/new.exr
run regress m9/m.json -o m9/out --update
expect_one_error 2 "9: --update, a golden that is OUT/cases/NAME/new.exr"
cmp -s probe.exr m9/out/cases/bad/new.exr || die "9: the golden at OUT/cases/bad/new.exr was deleted or replaced"
pass "9: a golden that is a case's working file is refused before any render"
fi

# ------------------------------------------------------ 10: SIGPIPE
if section 10; then
# 512x384: an EXR of ~300 KB, several times what a pipe holds, so the write meets the closed pipe.
mkdir -p t10
timeout 60 "$BIN" render scene.gltf -o /dev/stdout --png t10/p.png --size 512x384 2>t10/err | head -c 10 >/dev/null
st=${PIPESTATUS[0]}
[ "$st" -eq 1 ] || die "10: render -o /dev/stdout | head -c 10: exit $st, expected 1 (an error line, not SIGPIPE)"
[ "$(wc -l <t10/err)" -eq 1 ] && grep -q '^vkphong: error: .*pipe' t10/err || die "10: closed pipe: not one error line: $(cat t10/err)"
no_leftovers t10 "10: render into a closed pipe"
[ ! -e t10/p.png ] || die "10: the PNG was committed after the stream failed"
pass "10: a closed pipe is one error line (exit 1), temporaries removed"
fi

# ------------------------------------------------------ 11: interrupting regress -j2
if section 11; then
mkdir -p m11
cat >m11/slow.sh <<EOF
#!/bin/sh
echo \$\$ >>"$TMP/m11/pids"
sleep 0.3
exec "$BIN" "\$@"
EOF
chmod +x m11/slow.sh
cases=""
for i in 1 2 3 4 5 6 7 8; do cases="$cases${cases:+, }{\"name\": \"c$i\", \"scene\": \"../scene.gltf\"}"; done
manifest m11/m.json "$cases"
for attempt in 1 2 3; do
  rm -f m11/pids
  # SIGTERM: one handler serves SIGINT, SIGTERM and SIGHUP (a script's background job starts with SIGINT ignored).
  "$BIN" regress m11/m.json -o m11/out -j2 --update --vkphong "$TMP/m11/slow.sh" >/dev/null 2>&1 &
  pid=$!
  sleep "0.$((attempt * 3))"
  kill -TERM $pid
  wait $pid
  sleep 1.5
  for child in $(cat m11/pids 2>/dev/null); do
    kill -0 "$child" 2>/dev/null && { kill -9 -- "-$child" 2>/dev/null; die "11: attempt $attempt: render $child outlived regress"; }
  done
  left=$(find m11 -name '.*.tmp.*' | head -1)
  [ -z "$left" ] || die "11: attempt $attempt: temporary left: $left"
  ls m11/*.exr >/dev/null 2>&1 && die "11: attempt $attempt: an interrupted --update wrote a golden"
done
pass "11: SIGTERM to regress -j2 stops and reaps every render, leaves no temporary (3 attempts)"
fi

# ------------------------------------------------------ 12-14: FIFOs where files belong
if section 12 || section 13 || section 14; then
mkdir -p m12
mkfifo m12/fifo.exr
run diff m12/fifo.exr probe.exr
expect_one_error 2 "12: diff FIFO.exr"
grep -q 'FIFO' "$TMP/stderr" || die "12: diff FIFO: the error does not say it is a FIFO"
manifest m12/m.json '{"name": "f", "scene": "../scene.gltf", "golden": "fifo.exr"}'
run regress m12/m.json -o m12/out
[ $status -eq 1 ] && grep -q 'FIFO' "$TMP/stdout" || die "12: regress with a FIFO golden: exit $status, not an error case naming the FIFO"
pass "12: a FIFO as an EXR input is refused (diff, regress), not waited on"
manifest m12/m2.json '{"name": "g", "scene": "../scene.gltf"}'
mkdir -p m12/out2/cases/g
mkfifo m12/out2/cases/g/render.log
run regress m12/m2.json -o m12/out2
[ $status -eq 1 ] || die "13: regress with a FIFO as render.log: exit $status (the case has no golden: 1)"
[ -f m12/out2/cases/g/render.log ] && [ ! -p m12/out2/cases/g/render.log ] || die "13: render.log is still a FIFO"
pass "13: a FIFO planted as OUT/cases/NAME/render.log is replaced, not opened"
mkfifo m12/status
TEST_SHARD_STATUS_FILE=m12/status run regress m12/m2.json -o m12/out3
expect_one_error 1 "14: TEST_SHARD_STATUS_FILE naming a FIFO"
exec 3<>m12/status
TEST_SHARD_STATUS_FILE=m12/status run regress m12/m2.json -o m12/out3
exec 3>&-
expect_one_error 1 "14: TEST_SHARD_STATUS_FILE naming a FIFO with a reader"
pass "14: TEST_SHARD_STATUS_FILE naming a FIFO is one error line, no hang"
fi

# ------------------------------------------------------ 16: the pipeline cache
if section 16; then
mkdir -p c16
XDG_CACHE_HOME=$TMP/c16 run render scene.gltf -o c16.exr "${SMALL[@]}"
cache=$(ls c16/vkphong/pipelines-*.bin 2>/dev/null | head -1)
[ -n "$cache" ] || die "16: no pipeline cache written under XDG_CACHE_HOME"
rm -f "$cache"; mkfifo "$cache"
XDG_CACHE_HOME=$TMP/c16 run render scene.gltf -o c16.exr "${SMALL[@]}"
[ $status -eq 0 ] && grep -q 'warning: .*pipeline cache.*FIFO' "$TMP/stderr" || die "16: a FIFO as the pipeline cache: exit $status, no warning"
[ -f "$cache" ] && [ ! -p "$cache" ] || die "16: the FIFO was not replaced by a cache file"
rm -f "$cache"; ln -s /dev/zero "$cache"
XDG_CACHE_HOME=$TMP/c16 run render scene.gltf -o c16.exr "${SMALL[@]}"
[ $status -eq 0 ] && grep -q 'warning: .*pipeline cache' "$TMP/stderr" || die "16: a link to /dev/zero as the pipeline cache: exit $status, no warning"
echo "user data" >c16/user-file
rm -f "$cache"; ln -s "$TMP/c16/user-file" "$cache"
XDG_CACHE_HOME=$TMP/c16 run render scene.gltf -o c16.exr "${SMALL[@]}"
[ $status -eq 0 ] || die "16: a link to a user file as the pipeline cache: exit $status"
[ "$(cat c16/user-file)" = "user data" ] || die "16: the pipeline cache wrote through a symlink into a user file"
pass "16: a FIFO, a link to /dev/zero or to a user file as the pipeline cache: a warning, never a hang or a write through"
fi

# ------------------------------------------------------ 4-6, 15, 18, 19: shard folders from another job
if section 4 || section 5 || section 6 || section 15 || section 18 || section 19 || section 23; then
mkdir -p sh
manifest sh/m.json '{"name": "a", "scene": "../scene.gltf"}, {"name": "b", "scene": "../scene.gltf", "shading": "flat"}'
run regress sh/m.json -o sh/u --update
for i in 0 1; do run regress sh/m.json -o sh/s$i --shard $i/2; [ $status -eq 0 ] || die "shard $i/2: exit $status"; done
fresh_shards() { rm -rf sh/x0 sh/x1 sh/merged; cp -r sh/s0 sh/x0; cp -r sh/s1 sh/x1; }
# expect_refused_merge WHAT: exit 2, one line, and nothing written to sh/merged.
expect_refused_merge() {
  expect_one_error 2 "$1"
  grep -q 'type_error\|json.exception' "$TMP/stderr" && die "$1: a library message"
  [ ! -e sh/merged/report.html ] || die "$1: the refused merge wrote a report"
}
fi
if section 4; then
fresh_shards
sed -i 's|<h1>|<script>alert(1)</script><h1>|; s|data-case="a"|data-case="a"><script>alert(2)</script><b x="|' sh/x0/report.html
echo '<testsuite name="x"><<<not xml' >sh/x0/junit.xml
run regress --merge sh/merged sh/x0 sh/x1
[ $status -eq 0 ] || die "4: merging shards with tampered report.html and junit.xml: exit $status"
grep -qi '<script' sh/merged/report.html && die "4: a shard's <script> reached the merged report"
well_formed sh/merged/junit.xml || die "4: the merged junit.xml is not well-formed"
[ "$(grep -c '<testcase ' sh/merged/junit.xml)" -eq 2 ] || die "4: the merged junit.xml does not hold both cases"
pass "4: --merge rebuilds junit.xml and report.html from results.json (a shard's HTML and XML are not copied)"
fi
if section 5; then
fresh_shards
echo secret >sh/secret.txt
rm -f sh/x0/cases/a/new.png; ln -s "$TMP/sh/secret.txt" sh/x0/cases/a/new.png
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "5: a symlink in a shard folder"
grep -rqs secret sh/merged && die "5: --merge published what a shard's symlink points to"
fresh_shards
rm -rf sh/x0/cases/a; ln -s "$TMP/sh/s1/cases/b" sh/x0/cases/a
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "5: a shard's case folder that is a symlink"
pass "5: --merge follows no symlink inside a shard folder"
fi
if section 6; then
fresh_shards
sum=$(cat sh/x0/results.json sh/x0/junit.xml sh/x0/report.html | md5sum)
run regress --merge sh/x0 sh/x0 sh/x1
expect_one_error 2 "6: --merge OUT where OUT is a shard"
run regress --merge sh/x0/inner sh/x0 sh/x1
expect_one_error 2 "6: --merge OUT inside a shard"
[ "$(cat sh/x0/results.json sh/x0/junit.xml sh/x0/report.html | md5sum)" = "$sum" ] || die "6: --merge overwrote a shard's files"
pass "6: --merge refuses an OUT that is, or lies inside, a shard folder"
fi
if section 15; then
fresh_shards
python3 -c 'import sys; n = int(sys.argv[2]); open(sys.argv[1], "w").write("[" * n + "]" * n)' sh/x0/results.json 30000
start=$(date +%s)
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "15: results.json nested 30,000 deep"
grep -q 'nested deeper' "$TMP/stderr" || die "15: the error does not say the nesting is too deep"
python3 -c 'import sys; n = int(sys.argv[2]); open(sys.argv[1], "w").write("{\"a\":" * n + "1" + "}" * n)' sh/x0/results.json 100000
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "15: results.json nested 100,000 deep"
[ $(( $(date +%s) - start )) -lt 10 ] || die "15: deep results.json took 10 s or more"
python3 -c 'import sys; open(sys.argv[1], "w").write("{\"vkphong_regress\": 1, \"cases\": " + "[" * 100000 + "]" * 100000 + "}")' sh/deep.json
run regress sh/deep.json -o sh/deep
expect_one_error 2 "15: a manifest nested 100,000 deep"
pass "15: JSON nested 30,000 or 100,000 deep (results.json, a manifest) is refused at once"
fi
if section 18; then
fresh_shards
run regress --merge sh/merged sh/x0
expect_refused_merge "18: a missing shard"
grep -q 'shard(s) 1 of 2 missing' "$TMP/stderr" || die "18: the error does not name the missing shard"
manifest sh/other.json '{"name": "z", "scene": "../scene.gltf"}, {"name": "y", "scene": "../scene.gltf"}, {"name": "w", "scene": "../scene.gltf"}'
run regress sh/other.json -o sh/o1 --shard 1/2
run regress --merge sh/merged sh/x0 sh/o1
expect_refused_merge "18: shards of another manifest"
run regress sh/m.json -o sh/t1 --shard 1/3
run regress --merge sh/merged sh/x0 sh/t1
expect_refused_merge "18: shards of another shard count"
python3 - sh/x1/results.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["cases"] = []; json.dump(d, open(sys.argv[1], "w"))
PY
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "18: a shard's results.json without its cases"
echo '[]' >sh/x1/results.json
run regress --merge sh/merged sh/x0 sh/x1
expect_refused_merge "18: results.json []"
pass "18: --merge refuses a missing shard, another manifest or shard count, a shard without its cases"
fi
if section 19; then
for edit in 'd["cases"][0]["outcome"] = 5' 'd["cases"][0]["name"] = ["x"]' 'd["cases"][0]["figures"]["max_pixel"] = "here"' \
            'd["cases"][0]["name"] = "../../etc"' 'del d["cases"][0]["case"]' 'd["shard"]["count"] = -1'; do
  fresh_shards
  python3 - sh/x0/results.json "$edit" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); exec(sys.argv[2]); json.dump(d, open(sys.argv[1], "w"))
PY
  run regress --merge sh/merged sh/x0 sh/x1
  expect_refused_merge "19: results.json with $edit"
  grep -q 'results.json: ' "$TMP/stderr" || die "19: $edit: the error does not name the file"
done
pass "19: malformed results.json entries are one usage error naming the file and key (exit 2, nothing written)"
fi

# ------------------------------------------------------ 8, 17: names that XML or JSON cannot hold as they are
if section 8; then
mkdir -p m8
cp scene.gltf "m8/a$(printf '\xef\xbf\xbe')b$(printf '\xef\xbf\xbf').gltf"
manifest m8/m.json "{\"name\": \"nc\", \"scene\": \"a\\ufffeb\\uffff.gltf\"}"
run regress m8/m.json -o m8/out
[ $status -eq 1 ] || die "8: a scene named with U+FFFE/U+FFFF: exit $status (no golden: 1)"
well_formed m8/out/junit.xml || die "8: junit.xml with U+FFFE/U+FFFF is not well-formed"
pass "8: JUnit stays well-formed with U+FFFE and U+FFFF in a scene's name"
fi
if section 17; then
latin=$(printf 'caf\xe9')
mkdir -p "m17/$latin"
cp scene.gltf "m17/$latin/s.gltf"
manifest "m17/$latin/m.json" '{"name": "n", "scene": "s.gltf"}'
run regress "m17/$latin/m.json" -o m17/out --update
[ $status -eq 0 ] || die "17: a scene under a Latin-1 folder name: exit $status"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' m17/out/results.json || die "17: results.json is not valid JSON"
grep -q 'caf\\\\xE9' m17/out/results.json || die "17: the Latin-1 byte is not written as \\xE9 in results.json"
well_formed m17/out/junit.xml || die "17: junit.xml with a Latin-1 path is not well-formed"
run diff "m17/$latin/n.exr" "m17/$latin/n.exr" --json -
[ $status -eq 0 ] || die "17: diff --json of identical images under a Latin-1 folder: exit $status"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$TMP/stdout" || die "17: diff --json: not valid JSON"
pass "17: paths that are not UTF-8 are written as \\xHH in results.json, JUnit and diff --json; the run is kept"
fi

# ------------------------------------------------------ 7, 24: glTF file names
# tri_scene FILE BUFFER_URI: a one-triangle scene whose buffer is the external file BUFFER_URI.
tri_scene() {
  python3 - "$1" "$2" <<'PY'
import json, struct, sys
gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": [{"uri": sys.argv[2], "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]}
json.dump(gltf, open(sys.argv[1], "w"))
PY
}
tri_buffer() { python3 -c 'import struct, sys; open(sys.argv[1], "wb").write(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0))' "$1"; }
if section 7; then
mkdir -p P/assets P/secret
tri_buffer P/secret/key.bin
tri_scene 'P/assets/..\evil.gltf' secret/key.bin
run render 'P/assets/..\evil.gltf' -o e7.exr "${SMALL[@]}"
[ $status -ne 0 ] || die "7: 'P/assets/..\\evil.gltf' read P/secret/key.bin (the backslash moved the scene's folder)"
grep -q 'no such file' "$TMP/stderr" || die "7: the error is not that P/assets/secret/key.bin does not exist"
tri_buffer P/assets/ok.bin
tri_scene 'P/assets/a\b.gltf' ok.bin
run render 'P/assets/a\b.gltf' -o e7.exr "${SMALL[@]}"
[ $status -eq 0 ] || die "7: a scene named 'a\\b.gltf' does not read its own folder's buffer: exit $status"
pass "7: a backslash in a scene's file name is a byte of the name, not a folder separator"
fi
if section 24; then
mkdir -p p24
tri_buffer 'p24/a+b.bin'
tri_scene p24/plus.gltf 'a+b.bin'
run render p24/plus.gltf -o p24.exr "${SMALL[@]}"
[ $status -eq 0 ] || die "24: buffer uri 'a+b.bin' is not read as the file a+b.bin: exit $status"
tri_buffer 'p24/a b.bin'
tri_scene p24/space.gltf 'a%20b.bin'
run render p24/space.gltf -o p24.exr "${SMALL[@]}"
[ $status -eq 0 ] || die "24: buffer uri 'a%20b.bin' is not the file 'a b.bin': exit $status"
pass "24: '+' in a glTF URI is a plus (percent escapes still decode)"
fi

# ------------------------------------------------------ 20-23, 25: messages and silent acceptance
if section 20; then
run diff probe.exr probe.exr --json - --heatmap /dev/stdout
expect_one_error 2 "20: diff --json - --heatmap /dev/stdout"
pass "20: diff --json - with --heatmap /dev/stdout is refused (two outputs, one file)"
fi
if section 21 || section 22; then
mkdir -p m21/d
manifest m21/m.json '{"name": "c", "scene": "../scene.gltf"}'
run regress m21/m.json -o m21/out --update
mkdir -p m21/out/cases/c
ln -sfn "$TMP/m21/nowhere" m21/out/cases/c/render.log
run regress m21/m.json -o m21/out
[ $status -eq 0 ] && [ -f m21/out/cases/c/render.log ] && [ ! -L m21/out/cases/c/render.log ] ||
  die "21: a symlinked render.log: exit $status, or it is still a link"
manifest m21/dot.json '{"name": "c", "scene": "../scene.gltf", "golden": "."}'
run regress m21/dot.json -o m21/out --update
expect_one_error 2 "21: golden \".\""
grep -q 'names a folder, not a file' "$TMP/stderr" || die "21: golden \".\": the error does not say it names a folder"
manifest m21/dir.json '{"name": "c", "scene": "../scene.gltf", "golden": "d"}'
run regress m21/dir.json -o m21/out --update
expect_one_error 2 "21: golden naming a folder"
grep -q 'a folder' "$TMP/stderr" || die "21: a golden naming a folder: the error does not say so"
run regress m21 -o m21/out
expect_one_error 2 "22: regress DIR"
grep -q 'directory' "$TMP/stderr" || die "22: regress DIR: the error does not say it is a folder"
TEST_SHARD_INDEX=0 TEST_TOTAL_SHARDS=1000000000 run regress m21/m.json -o m21/out
expect_one_error 2 "22: TEST_TOTAL_SHARDS=1000000000"
grep -q 'expected 0 to 1000000' "$TMP/stderr" || die "22: TEST_TOTAL_SHARDS=1000000000: the error does not give the range"
run regress m21/m.json -o m21/out --jobs -3
expect_one_error 2 "22: --jobs -3"
grep -q 'expected 1 to' "$TMP/stderr" || die "22: --jobs -3: the error does not give the range"
cp scene.gltf "$(printf 'm21/esc\033[31m.gltf')"
run render "$(printf 'm21/esc\033[31m.gltf')" -o m21/out.exr --size 0x0
grep -q "$(printf '\033')" "$TMP/stderr" && die "22: a raw ESC byte from a scene path reached the terminal"
pass "21-22: messages name the true cause (render.log link, golden '.' or a folder, regress DIR, ranges); no raw ESC"
fi
if section 23; then
manifest m23.json '{"name": "c", "scene": "scene.gltf"}'
run regress m23.json -o o23 --only ''
expect_one_error 2 "23: --only ''"
run regress --merge o23m sh/s0 sh/s1 --timeout 5
expect_one_error 2 "23: --merge --timeout"
grep -q -- '--timeout does not apply' "$TMP/stderr" || die "23: --merge --timeout: the error does not name it"
run regress --merge o23m sh/s0 sh/s1 --progress
expect_one_error 2 "23: --merge --progress"
[ ! -e o23m ] || die "23: a refused --merge wrote its folder"
pass "23: --only '' is refused; --merge refuses --timeout and --progress"
fi
if section 25; then
manifest m25.json '{"name": "c", "scene": "scene.gltf", "golden": "deep/er/c.exr"}, {"name": "d", "scene": "scene.gltf", "golden": "/abs/d.exr"}'
run regress m25.json -o o25/x --update
expect_one_error 2 "25: a refused --update"
[ ! -e deep ] && [ ! -e o25 ] || die "25: a refused --update left folders behind: $(ls -d deep o25 2>/dev/null)"
pass "25: a refused --update leaves no folder behind"
fi

echo "$passed passed"
