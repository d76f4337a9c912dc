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

echo "$passed passed"
