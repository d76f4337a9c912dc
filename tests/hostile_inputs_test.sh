#!/usr/bin/env bash
# Inputs that are not the user's (docs/robustness.md, "Inputs that are not
# yours"): a manifest from a pull request, a shard folder from another CI job,
# an output folder committed with links in it, FIFOs where files belong. Each
# section is one defect of issue 28 and fails on the build before its fix.
# Everything happens in a temporary folder: its own manifests, shard folders,
# links and FIFOs; bind mounts and chattr only as root (skipped with a message
# otherwise).
# usage: hostile_inputs_test.sh VKPHONG_BINARY REPO_ROOT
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

run render scene.gltf -o probe.exr "${SMALL[@]}"
skip_without_device
[ $status -eq 0 ] || die "render of the test scene: exit $status"

# ------------------------------------------------------ 1: a scene that reads as an option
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

echo "$passed passed"
