#!/usr/bin/env bash
# vkphong regress as CI jobs run it: GitLab's CI_NODE_INDEX/CI_NODE_TOTAL
# (1-based) and CircleCI's CIRCLE_NODE_INDEX/CIRCLE_NODE_TOTAL pick the shard
# (the exact partition for every protocol and N is tests/sharding_test.cpp's);
# --merge joins the jobs' folders into one JUnit file holding every case once,
# and refuses overlapping shards and folders that are not regress outputs.
# usage: regress_ci_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no Vulkan device (ctest skip).
set -u
source "$(dirname "$0")/regress_harness.sh"
require_device

cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, "defaults": {"size": "16x8", "half": true},
 "cases": [
  {"name": "flat", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "flat"},
  {"name": "gouraud", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "gouraud"},
  {"name": "phong", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "phong"}]}
JSON
regress "$BIN" regress "$TMP/m.json" -o "$TMP/update" --update -j2 || die "writing the goldens"

# GitLab: `parallel: 2` runs jobs with CI_NODE_INDEX 1 and 2.
for i in 1 2; do
  regress CI_NODE_INDEX=$i CI_NODE_TOTAL=2 "$BIN" regress "$TMP/m.json" -o "$TMP/gitlab$i" || die "GitLab job $i/2"
done
[ "$(junit_names "$TMP/gitlab1/junit.xml")" = "flat phong" ] || die "CI_NODE_INDEX=1 of 2 is not cases 0 and 2: $(junit_names "$TMP/gitlab1/junit.xml")"
regress "$BIN" regress --merge "$TMP/merged" "$TMP/gitlab1" "$TMP/gitlab2" || die "--merge of the GitLab jobs"
[ "$(junit_names "$TMP/merged/junit.xml")" = "flat gouraud phong" ] || die "merged JUnit: $(junit_names "$TMP/merged/junit.xml")"
python3 - "$TMP/merged" <<'PY' || die "merged outputs"
import json, sys, xml.etree.ElementTree as E
root = E.parse(sys.argv[1] + "/junit.xml").getroot()
assert root.tag == "testsuites" and root.get("tests") == "3" and root.get("failures") == "0", root.attrib
assert len(root.findall("testsuite")) == 2, "one testsuite per shard"
assert sorted(r["name"] for r in json.load(open(sys.argv[1] + "/results.json"))["cases"]) == ["flat", "gouraud", "phong"]
PY
echo "ok: GitLab CI_NODE_INDEX 1..2 of 2 (1-based) run every case once; --merge gives one JUnit file of all 3"

# CircleCI: CIRCLE_NODE_INDEX 0-based.
regress CIRCLE_NODE_INDEX=1 CIRCLE_NODE_TOTAL=2 "$BIN" regress "$TMP/m.json" -o "$TMP/circle1" || die "CircleCI node 1/2"
[ "$(junit_names "$TMP/circle1/junit.xml")" = "gouraud" ] || die "CIRCLE_NODE_INDEX=1 of 2 is not case 1"
echo "ok: CircleCI CIRCLE_NODE_INDEX=1 of 2 runs case 1"

regress CI_NODE_INDEX=0 CI_NODE_TOTAL=2 "$BIN" regress "$TMP/m.json" -o "$TMP/bad"
[ $? -eq 2 ] && grep -q "CI_NODE_INDEX is 1-based" "$TMP/err" || die "CI_NODE_INDEX=0: not a usage error naming it"
regress "$BIN" regress --merge "$TMP/overlap" "$TMP/gitlab1" "$TMP/gitlab1"
[ $? -eq 2 ] && grep -q "shards overlap" "$TMP/err" || die "merging a shard twice is not refused"
[ ! -e "$TMP/overlap" ] || die "a refused merge wrote into its output folder"
regress "$BIN" regress --merge "$TMP/nothing" "$TMP/no-such-folder"
[ $? -eq 2 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] && grep -q "^vkphong: error: .*junit.xml" "$TMP/err" || die "merging a missing folder: not one usage error"
echo "ok: CI_NODE_INDEX=0, overlapping shards and a missing folder are usage errors (exit 2, one line, nothing written)"
