#!/usr/bin/env bash
# The HTML report of `vkphong regress` in a real browser: headless Chromium
# (Debian's chromium) loads a report with a failing, a passing and a skipped
# case, run as two shards and merged (regress --merge); the DOM must hold every
# case (with its golden, new image and heatmap where rendered; the pass's
# collapsed), the failure first, and the screenshot must show each case's
# badge and the images (their pixels, not just the page's background).
# usage: report_chromium_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no chromium or no Vulkan device (ctest skip).
set -u
source "$(dirname "$0")/regress_harness.sh"
require_chromium
require_device

cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, "assets": "no-such-assets",
 "defaults": {"size": "96x48", "half": true, "thresholds": {"fail": 0.001}},
 "cases": [
  {"name": "passing-phong", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "phong"},
  {"name": "failing-gouraud", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "gouraud"},
  {"name": "skipped-asset", "scene": "\${assets}/none.gltf"}]}
JSON
env -u VKPHONG_ASSETS "$BIN" regress "$TMP/m.json" -o "$TMP/setup" --update >/dev/null 2>&1 || die "writing the goldens"
cp "$TMP/passing-phong.exr" "$TMP/failing-gouraud.exr"  # Phong where Gouraud is expected
# Two shards, as two CI jobs would run them, merged into the one report a person opens.
env -u VKPHONG_ASSETS "$BIN" regress "$TMP/m.json" -o "$TMP/shard0" --shard 0/2 >"$TMP/stdout" 2>&1 ||
  die "shard 0/2 (passing and skipped cases) should pass: $(tail -1 "$TMP/stdout")"
env -u VKPHONG_ASSETS "$BIN" regress "$TMP/m.json" -o "$TMP/shard1" --shard 1/2 >"$TMP/stdout" 2>&1
[ $? -eq 1 ] || die "shard 1/2 should fail (the failing case): $(tail -1 "$TMP/stdout")"
"$BIN" regress --merge "$TMP/out" "$TMP/shard0" "$TMP/shard1" >"$TMP/stdout" 2>&1
[ $? -eq 1 ] || die "the merged report's run should fail (one failing case): $(tail -1 "$TMP/stdout")"
rm -rf "$TMP/shard0" "$TMP/shard1"  # the merged report must stand alone

run_chromium --dump-dom "file://$TMP/out/report.html" >"$TMP/dom.html" || die "chromium --dump-dom failed: $(tail -3 "$TMP/chromium.log")"
run_chromium --window-size=1280,2400 --hide-scrollbars --screenshot="$TMP/shot.png" "file://$TMP/out/report.html" >/dev/null ||
  die "chromium --screenshot failed: $(tail -3 "$TMP/chromium.log")"
[ -s "$TMP/shot.png" ] || die "no screenshot"

TESTS_DIR=$(dirname "$0") PYTHONDONTWRITEBYTECODE=1 python3 - "$TMP/dom.html" "$TMP/shot.png" "$TMP/out" <<'PY' || exit 1
import os, re, sys
dom, shot, out = sys.argv[1:4]
html = open(dom).read()
def fail(msg):
    print("FAIL: " + msg); sys.exit(1)
sections = re.findall(r'<section class="case [^"]*" id="case-([^"]+)" data-case="[^"]+" data-outcome="([^"]+)">(.*?)</section>', html, re.S)
got = [(n, o) for n, o, _ in sections]
if got != [("failing-gouraud", "fail"), ("passing-phong", "pass"), ("skipped-asset", "skipped")]:
    fail("DOM cases/order: %s" % got)
for name, outcome, body in sections:
    imgs = re.findall(r'<img src="([^"]+)"', body)
    want = 0 if outcome == "skipped" else 3
    if len(imgs) != want:
        fail("%s: %d images in the DOM, expected %d" % (name, len(imgs), want))
    for src in imgs:
        if not os.path.getsize(os.path.join(out, src)):
            fail("%s: %s is empty" % (name, src))
    if outcome != "skipped" and "max error" not in body:
        fail("%s: no figures" % name)
    if (outcome == "pass") != ("<details>" in body):
        fail("%s: only a pass is collapsed (<details>)" % name)
if not re.search(r'<testsuites name="vkphong regress" tests="3" failures="1" errors="0" skipped="1" time="[0-9.]+">',
                 open(os.path.join(out, "junit.xml")).read()):
    fail("the merged junit.xml's totals")
print("ok: merged DOM shows the 3 cases, failure first, pass collapsed, with their images and figures")

sys.path.insert(0, os.environ["TESTS_DIR"])
import report_screenshot
w, h, bpp, rows = report_screenshot.rows(shot)
stride = w * bpp
def count(rgb, tol=3):
    n = 0
    for line in rows:
        for x in range(0, stride, bpp):
            if abs(line[x] - rgb[0]) <= tol and abs(line[x + 1] - rgb[1]) <= tol and abs(line[x + 2] - rgb[2]) <= tol:
                n += 1
    return n
checks = {"fail badge": (198, 40, 40), "pass badge": (46, 125, 50), "skipped case border": (158, 158, 158),
          "heatmap top colour (legend and the failing pixels)": (252, 255, 164)}
for what, rgb in checks.items():
    n = count(rgb)
    if n < 40:
        fail("screenshot (%dx%d): %s %s: only %d pixels" % (w, h, what, rgb, n))
    print("ok: screenshot shows the %s (%d pixels)" % (what, n))
# The renders: lit grey spheres, i.e. many distinct neutral tones beyond the page's few.
greys = set()
for line in rows:
    for x in range(0, stride, bpp):
        r, g, b = line[x], line[x + 1], line[x + 2]
        if abs(r - g) <= 2 and abs(g - b) <= 2 and 30 < r < 230:
            greys.add(r)
if len(greys) < 60:
    fail("screenshot: only %d grey levels: the renders are not shown" % len(greys))
print("ok: screenshot shows the renders (%d grey levels)" % len(greys))
PY
