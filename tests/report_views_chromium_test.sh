#!/usr/bin/env bash
# The report's compare views (slide, blend, toggle, error map) in headless
# Chromium, driven by the keyboard: a copy of a report with one failing case
# gets a script appended that sends the keys a person would press (1-4, Right,
# Space) to the views and writes what each did (the view chosen, the new
# image's clip and opacity, the slider, which panel shows) into the page;
# --dump-dom reads it back. A pass has no views and stays collapsed. The
# screenshot (KEEP_SHOT=FILE keeps it) must show the divider's colour.
# usage: report_views_chromium_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no chromium or no Vulkan device (ctest skip).
set -u
source "$(dirname "$0")/regress_harness.sh"
require_chromium
require_device
cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, "defaults": {"size": "96x48", "half": true, "thresholds": {"fail": 0.001}},
 "cases": [
  {"name": "passing-phong", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "phong"},
  {"name": "failing-gouraud", "scene": "$ROOT/scenes/shading_compare.gltf", "shading": "gouraud"}]}
JSON
env -u CI "$BIN" regress "$TMP/m.json" -o "$TMP/setup" --update >/dev/null 2>&1 || die "writing the goldens"
cp "$TMP/passing-phong.exr" "$TMP/failing-gouraud.exr"
env -u CI -u GITHUB_ACTIONS "$BIN" regress "$TMP/m.json" -o "$TMP/out" >/dev/null 2>&1
[ $? -eq 1 ] || die "the run should fail (one failing case)"
{ sed 's|</body></html>||' "$TMP/out/report.html"; cat <<'HTML'
<script>
(function () {
  var log = [], v = document.querySelector('#case-failing-gouraud .views');
  function key(target, k) { target.dispatchEvent(new KeyboardEvent('keydown', {key: k, bubbles: true, cancelable: true})); }
  function state(step) {
    var top = v.querySelector('.top');
    log.push({step: step, view: v.dataset.view, clip: top.style.clipPath, opacity: top.style.opacity,
              range: v.querySelector('input[type=range]').value,
              stage: getComputedStyle(v.querySelector('.stage')).display,
              errormap: getComputedStyle(v.querySelector('.errormap')).display,
              selected: v.querySelector('[aria-selected=true]').dataset.view,
              showing: v.querySelector('.showing').textContent});
  }
  state('start');
  key(v, 'ArrowRight'); state('right');
  key(v, '2'); state('2');
  key(v, 'ArrowLeft'); state('left');
  key(v, '3'); state('3');
  key(v, ' '); state('space');
  key(v, '4'); state('4');
  var tab = v.querySelector('[role=tab][data-view=error]'); tab.focus(); key(tab, 'ArrowRight'); state('tab-right');
  var pre = document.createElement('pre'); pre.id = 'views-log'; pre.textContent = JSON.stringify(log);
  document.body.appendChild(pre);
})();
</script></body></html>
HTML
} >"$TMP/out/driven.html"
run_chromium --dump-dom "file://$TMP/out/driven.html" >"$TMP/dom.html" || die "chromium --dump-dom failed: $(tail -3 "$TMP/chromium.log")"
run_chromium --window-size=900,900 --hide-scrollbars --screenshot="$TMP/shot.png" "file://$TMP/out/report.html" >/dev/null ||
  die "chromium --screenshot failed: $(tail -3 "$TMP/chromium.log")"
TESTS_DIR=$(dirname "$0") PYTHONDONTWRITEBYTECODE=1 python3 - "$TMP/dom.html" "$TMP/shot.png" <<'PY' || exit 1
import html, json, os, re, sys
dom = open(sys.argv[1]).read()
def fail(msg):
    print("FAIL: " + msg); sys.exit(1)
m = re.search(r'<pre id="views-log">(.*?)</pre>', dom, re.S)
if not m: fail("the driving script did not run (no views-log)")
log = {s["step"]: s for s in json.loads(html.unescape(m.group(1)))}
exp = {
  "start": dict(view="slide", clip="inset(0px 0px 0px 50%)", range="50", stage="inline-block", errormap="none"),
  "right": dict(view="slide", clip="inset(0px 0px 0px 55%)", range="55"),
  "2": dict(view="blend", clip="none", opacity="0.55", selected="blend"),
  "left": dict(view="blend", opacity="0.5", range="50"),
  "3": dict(view="toggle", opacity="1", selected="toggle"),
  "space": dict(view="toggle", opacity="0", showing="showing: golden (Space or T flips)"),
  "4": dict(view="error", stage="none", errormap="block", selected="error"),
  "tab-right": dict(view="slide", selected="slide"),
}
for step, want in exp.items():
    got = log.get(step)
    if got is None: fail("no state after " + step)
    for k, v in want.items():
        if got[k] != v: fail("after %s: %s is %r, expected %r (%s)" % (step, k, got[k], v, got))
if re.search(r'id="case-passing-phong".*?class="views"', dom.split('id="case-failing-gouraud"')[0], re.S):
    fail("the passing case has compare views")
print("ok: keys 1-4 choose slide/blend/toggle/error map, Left/Right move the divider and the blend, Space flips the toggle, Right on the tabs moves on")
sys.path.insert(0, os.environ["TESTS_DIR"])
import report_screenshot
w, h, bpp, rows = report_screenshot.rows(sys.argv[2])
found = sum(1 for line in rows for x in range(w) if tuple(line[x * bpp:x * bpp + 3]) == (0xf9, 0xa8, 0x25))
if found < 100: fail("the screenshot shows no slide divider (%d divider-coloured pixels)" % found)
print("ok: the screenshot shows the slide view's divider (%d pixels)" % found)
PY
