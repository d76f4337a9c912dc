#!/usr/bin/env bash
# Goldens per device (docs/regression.md, "Goldens per device"), with the
# device simulated by VKPHONG_REGRESS_DEVICE (the renders are the real
# device's; only the key the goldens are looked up by changes): the plain
# goldens belong to the manifest's golden_device; another driver finds none
# (missing, never compared with them, never written with CI=true) until
# --update writes NAME@DRIVER.exr; a driver's golden wins over the plain one and
# NAME@DRIVER@VERSION.exr over that; results.json, the report and the JUnit file
# say which golden and why; a device's goldens are not "unused"; the real probe
# names the driver. Then a merge of two shards carries the golden choice and a
# case's FLIP figures into the merged results.json and report.
# usage: regress_devices_test.sh VKPHONG_BINARY REPO_ROOT
# Exit 0: passed; 1: failed; 77: no Vulkan device (ctest skip).
set -u
source "$(dirname "$0")/regress_harness.sh"
require_device
S=$ROOT/scenes/shading_compare.gltf
manifest() {  # $1: the golden_device line (or nothing)
  cat >"$TMP/m.json" <<JSON
{"vkphong_regress": 1, $1 "defaults": {"size": "16x8", "half": true},
 "cases": [
  {"name": "flat", "scene": "$S", "shading": "flat", "flip": {"fail": 0.5}},
  {"name": "phong", "scene": "$S", "shading": "phong"}]}
JSON
}
# choice FILE CASE: "level golden-file-name" of the case in a results.json.
choice() {
  python3 -c 'import json, os, sys
c = [c for c in json.load(open(sys.argv[1]))["cases"] if c["name"] == sys.argv[2]][0]
print(c["golden_choice"]["level"], os.path.basename(c["golden"]))' "$1" "$2"
}
manifest '"golden_device": "alpha",'

regress VKPHONG_REGRESS_DEVICE=alpha@1.0 "$BIN" regress "$TMP/m.json" -o "$TMP/a" --update || die "alpha: writing the goldens"
[ -s "$TMP/flat.exr" ] && [ -s "$TMP/phong.exr" ] && ! ls "$TMP"/*@*.exr 2>/dev/null || die "golden_device's driver did not write the plain goldens"
[ "$(choice "$TMP/a/results.json" flat)" = "plain flat.exr" ] || die "alpha: $(choice "$TMP/a/results.json" flat)"
plain_sum=$(cat "$TMP/flat.exr" "$TMP/phong.exr" | md5sum)
echo "ok: on golden_device's driver --update writes the plain goldens"

regress VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b"
[ $? -eq 1 ] || die "beta: another renderer's goldens did not leave the cases missing"
[ "$(grep -c '^missing: ' "$TMP/out")" -eq 2 ] || die "beta: not 2 missing cases"
grep -q "^missing: flat: no golden at .*flat@beta.exr (none for beta: the plain golden flat.exr is alpha's" "$TMP/out" ||
  die "beta: the missing line does not say whose the plain golden is: $(grep '^missing: flat' "$TMP/out")"
[ "$(choice "$TMP/b/results.json" flat)" = "none flat@beta.exr" ] || die "beta: $(choice "$TMP/b/results.json" flat)"
regress CI=true VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b-ci" --update
[ $? -eq 1 ] && ! ls "$TMP"/*@beta*.exr 2>/dev/null || die "CI=true --update wrote a device golden"
echo "ok: another driver finds no golden (the plain ones are alpha's, named as such); CI=true writes none"

regress VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b-up" --update || die "beta --update"
[ -s "$TMP/flat@beta.exr" ] && [ -s "$TMP/phong@beta.exr" ] || die "beta --update did not write NAME@beta.exr"
[ "$(cat "$TMP/flat.exr" "$TMP/phong.exr" | md5sum)" = "$plain_sum" ] || die "beta --update changed the plain goldens"
[ ! -e "$TMP/phong@beta@2.0.exr" ] || die "--update wrote a version golden nobody asked for"
echo "ok: --update on another driver writes NAME@beta.exr beside the plain goldens, which stay as they were"

# Which golden is read: a wrong driver golden for phong (flat's image) must fail
# on beta and nowhere else; a right version golden then wins over it.
cp "$TMP/flat.exr" "$TMP/phong@beta.exr"
regress VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b2"
[ $? -eq 1 ] && grep -q '^fail: phong: ' "$TMP/out" && ! grep -q '^fail: flat' "$TMP/out" || die "beta did not read phong@beta.exr"
[ "$(choice "$TMP/b2/results.json" phong)" = "driver phong@beta.exr" ] || die "beta: $(choice "$TMP/b2/results.json" phong)"
regress VKPHONG_REGRESS_DEVICE=alpha@7 "$BIN" regress "$TMP/m.json" -o "$TMP/a2" || die "alpha read beta's golden"
cp "$TMP/phong.exr" "$TMP/phong@beta@2.0.exr"
regress VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b3" || die "beta@2.0 did not read phong@beta@2.0.exr"
[ "$(choice "$TMP/b3/results.json" phong)" = "version phong@beta@2.0.exr" ] || die "beta@2.0: $(choice "$TMP/b3/results.json" phong)"
grep -q "phong@beta@2.0.exr: this driver version&apos;s golden (beta@2.0)" "$TMP/b3/report.html" || die "the report does not name the version golden"
grep -q "golden: phong@beta@2.0.exr (this driver version&apos;s golden (beta@2.0))" "$TMP/b3/junit.xml" || die "the JUnit file does not name the version golden"
python3 - "$TMP/b3/results.json" <<'PY' || die "results.json's device"
import json, sys
d = json.load(open(sys.argv[1]))["device"]
assert d["key"] == "beta@2.0" and d["driver"] == "beta" and d["source"] == "VKPHONG_REGRESS_DEVICE", d
PY
regress VKPHONG_REGRESS_DEVICE=beta@3.0 "$BIN" regress "$TMP/m.json" -o "$TMP/b4"
[ $? -eq 1 ] && [ "$(choice "$TMP/b4/results.json" phong)" = "driver phong@beta.exr" ] || die "beta@3.0 did not fall back to the driver golden"
echo "ok: NAME@DRIVER@VERSION.exr, then NAME@DRIVER.exr, then the plain golden; the report, JUnit and results.json say which and why"

cp "$TMP/flat.exr" "$TMP/gone@beta.exr"
regress VKPHONG_REGRESS_DEVICE=alpha "$BIN" regress "$TMP/m.json" -o "$TMP/a3" || die "alpha with device goldens beside"
grep -qx "unused golden: $TMP/gone@beta.exr (no case names it)" "$TMP/out" || die "an orphan device golden is not reported"
[ "$(grep -c '^unused golden: ' "$TMP/out")" -eq 1 ] || die "a case's device goldens were reported unused: $(grep '^unused' "$TMP/out")"
rm "$TMP/gone@beta.exr"
echo "ok: a case's goldens for other devices are not unused; an orphan one is"

manifest ''
regress VKPHONG_REGRESS_DEVICE=gamma "$BIN" regress "$TMP/m.json" -o "$TMP/g" || die "no golden_device: the plain goldens should be read"
grep -q "the manifest declares no golden_device" "$TMP/g/report.html" || die "no golden_device: the report does not say so"
regress VKPHONG_REGRESS_DEVICE="Beta 2" "$BIN" regress "$TMP/m.json" -o "$TMP/bad"
[ $? -eq 2 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] && grep -q "^vkphong: error: VKPHONG_REGRESS_DEVICE \"Beta 2\"" "$TMP/err" ||
  die "a malformed VKPHONG_REGRESS_DEVICE is not one usage error"
regress "$BIN" regress "$TMP/m.json" -o "$TMP/real" --only flat || die "the real device's run"
python3 - "$TMP/real/results.json" <<'PY' || die "the probed device"
import json, re, sys
d = json.load(open(sys.argv[1]))["device"]
assert d["source"] == "probed" and re.fullmatch(r"[a-z0-9.-]+(@[a-z0-9.-]+)?", d["key"]) and d["driver_id"] > 0, d
print("ok: the real device is probed: %s (VkDriverId %d, %s)" % (d["key"], d["driver_id"], d["name"]))
PY
[ $? -eq 0 ] || exit 1
echo "ok: without golden_device the plain goldens serve any driver (said so); a malformed key is a usage error"

# Two shards merged: the golden choice and the FLIP figures come through results.json.
for i in 0 1; do
  regress VKPHONG_REGRESS_DEVICE=beta@2.0 "$BIN" regress "$TMP/m.json" -o "$TMP/s$i" --shard $i/2
done
regress "$BIN" regress --merge "$TMP/merged" "$TMP/s0" "$TMP/s1" || die "--merge"
python3 - "$TMP/merged" <<'PY' || die "the merged outputs"
import json, re, sys
out = sys.argv[1]
cases = {c["name"]: c for c in json.load(open(out + "/results.json"))["cases"]}
assert cases["phong"]["golden_choice"]["level"] == "version", cases["phong"]["golden_choice"]
flip = cases["flat"]["flip"]
assert flip["statistic"] == "mean" and flip["verdict"] == "pass" and flip["mode"] == "hdr" and 0 <= flip["mean"] <= flip["max"], flip
k = cases["flat"]["case"]["flip"]
assert k == {"statistic": "mean", "fail": 0.5, "warn": 0.02, "ppd": k["ppd"], "mode": "hdr"}, k
html = open(out + "/report.html").read()
assert re.search(r"<th>FLIP</th><td>mean [0-9e.-]+, median", html), "no FLIP row in the merged report"
assert "phong@beta@2.0.exr: this driver version" in html, "no golden choice in the merged report"
PY
echo "ok: --merge carries the golden choice and the FLIP figures (results.json and the report rebuilt from it)"
regress VKPHONG_REGRESS_DEVICE=alpha "$BIN" regress "$TMP/m.json" -o "$TMP/s1-alpha" --shard 1/2
regress "$BIN" regress --merge "$TMP/mixed" "$TMP/s0" "$TMP/s1-alpha" || die "--merge of shards on two devices"
python3 - "$TMP/mixed/results.json" <<'PY' || die "the merged device of two devices"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["device"]["key"] == "" and r["device"]["source"] == "merge" and r["device"]["note"] == "shards on alpha, beta@2.0", r["device"]
assert {c["name"]: c["golden_choice"]["device"] for c in r["cases"]} == {"flat": "beta@2.0", "phong": "alpha"}, r["cases"]
PY
echo "ok: shards on two devices merge with no device of their own; each case keeps its own"
