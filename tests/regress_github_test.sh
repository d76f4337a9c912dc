#!/usr/bin/env bash
# vkphong regress under a simulated GitHub Actions environment
# (GITHUB_ACTIONS=true, GITHUB_STEP_SUMMARY=FILE): one ::error workflow
# command per failing case on stdout, parsed back (properties unescaped as
# GitHub does: the scene's "," and ":" arrive intact), and a Markdown table of
# the failures appended to the summary file (what was there is kept). A
# summary file that cannot be written is a warning, not a changed exit code;
# without GITHUB_ACTIONS nothing of this is printed.
# usage: regress_github_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no Vulkan device (ctest skip).
set -u
source "$(dirname "$0")/regress_harness.sh"
require_device

# A scene in a folder whose name needs GitHub's property escaping.
WEIRD="$TMP/we,ird:dir"
mkdir -p "$WEIRD"
cp "$ROOT/scenes/shading_compare.gltf" "$WEIRD/s.gltf"
manifest() {  # $1: shading of case "drift" (its golden is written with flat)
  cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, "defaults": {"size": "16x8", "half": true},
 "cases": [
  {"name": "steady", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "phong"},
  {"name": "drift", "scene": "$WEIRD/s.gltf", "shading": "$1"},
  {"name": "absent", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "gouraud", "golden": "g/absent.exr"}]}
JSON
}
manifest flat
regress "$BIN" regress "$TMP/m.json" -o "$TMP/up" --update --only steady,drift || die "writing the goldens"
manifest phong  # drift now fails, absent has no golden
printf '## earlier step\n\nkept\n' >"$TMP/summary.md"
regress GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY="$TMP/summary.md" "$BIN" regress "$TMP/m.json" -o "$TMP/gh"
[ $? -eq 1 ] || die "a failing run under GitHub Actions does not exit 1"
python3 - "$TMP/out" "$TMP/summary.md" "$WEIRD/s.gltf" "$TMP/m.json" <<'PY' || die "annotations or summary"
import re, sys
out, summary, weird_scene, manifest = sys.argv[1:]
def unescape(s, prop):
    for k, v in ([("%2C", ","), ("%3A", ":")] if prop else []) + [("%0A", "\n"), ("%0D", "\r"), ("%25", "%")]:
        s = s.replace(k, v)
    return s
errors = [l for l in open(out).read().splitlines() if l.startswith("::")]
assert len(errors) == 2, f"expected 2 ::error lines (drift, absent), got {errors}"
found = {}
for l in errors:
    m = re.fullmatch(r"::error ((?:[a-z]+=[^,:]*)(?:,[a-z]+=[^,:]*)*)::(.*)", l)
    assert m, f"not one well-formed ::error command: {l!r}"
    props = dict(p.split("=", 1) for p in m.group(1).split(","))
    assert set(props) == {"file", "title"}, props
    props = {k: unescape(v, True) for k, v in props.items()}
    found[props["title"]] = (props["file"], unescape(m.group(2), False))
assert set(found) == {"vkphong regress: drift fail", "vkphong regress: absent missing"}, found
assert found["vkphong regress: drift fail"][0] == weird_scene, found
assert "FAIL" in found["vkphong regress: drift fail"][1], found
assert "no golden" in found["vkphong regress: absent missing"][1], found
text = open(summary).read()
assert text.startswith("## earlier step\n\nkept\n"), "the summary file was truncated"
rows = [l for l in text.splitlines() if l.startswith("|")]
assert len(rows) == 4, f"header, separator and 2 failure rows expected: {rows}"
cells = lambda row: [c.strip() for c in re.split(r"(?<!\\)\|", row)[1:-1]]
assert cells(rows[0]) == ["case", "outcome", "figures"], rows[0]
assert all(re.fullmatch(r"-{3,}", c) for c in cells(rows[1])), rows[1]
body = {cells(r)[0]: cells(r) for r in rows[2:]}
assert all(len(c) == 3 for c in body.values()), body
assert body["drift"][1] == "fail" and body["absent"][1] == "missing", body
PY
echo "ok: 2 failures give 2 ::error lines (file and title unescaped back; the scene's ',' ':' intact) and a 3-column table appended"

regress GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY="$TMP/no/such/dir/summary.md" "$BIN" regress "$TMP/m.json" -o "$TMP/gh2"
[ $? -eq 1 ] || die "an unwritable summary changed the exit code"
grep -q "^vkphong: warning: cannot append the job summary" "$TMP/err" || die "no warning for an unwritable summary"
grep -q "^::error " "$TMP/out" || die "no annotations when the summary is unwritable"
echo "ok: an unwritable summary file is a warning; the run still exits 1 for its failures"

regress GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY="$TMP/s2.md" "$BIN" regress "$TMP/m.json" -o "$TMP/gh3" --only steady \
  || die "a passing run under GitHub Actions"
! grep -q "^::" "$TMP/out" || die "a passing run printed a workflow command"
grep -q "0 of 1 cases failing" "$TMP/s2.md" || die "a passing run's summary does not say 0 failing"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/plain"
! grep -q "^::" "$TMP/out" || die "::error printed outside GitHub Actions"
echo "ok: passes print no workflow command; outside GitHub Actions nothing of it"

# The golden workflow in CI: CI=true keeps a missing golden a failure even
# with --update, and writes nothing; a golden no case names is reported.
regress CI=true "$BIN" regress "$TMP/m.json" -o "$TMP/ci" --update --only absent
[ $? -eq 1 ] || die "CI=true --update with a missing golden does not fail"
[ ! -e "$TMP/g/absent.exr" ] || die "CI=true --update wrote a missing golden"
grep -q "^missing: absent: .*CI=true" "$TMP/out" || die "the missing golden's line does not say why (CI=true)"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/local" --update --only absent || die "--update outside CI"
[ -e "$TMP/g/absent.exr" ] || die "--update outside CI did not write the missing golden"
echo "ok: CI=true: a missing golden fails and is not written, even with --update; outside CI --update writes it"
cp "$TMP/g/absent.exr" "$TMP/g/left-over.exr"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/unused" --only steady || die "a run with a left-over golden"
grep -qx "unused golden: $TMP/g/left-over.exr (no case names it)" "$TMP/out" || die "the unused golden is not reported"
! grep -E "^unused golden: .*/(steady|drift|absent)\.exr" "$TMP/out" || die "a used golden was reported as unused"
echo "ok: a golden no case names is reported, once"
