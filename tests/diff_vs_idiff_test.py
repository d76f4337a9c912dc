#!/usr/bin/env python3
"""vkphong diff against OpenImageIO's idiff on the same pairs and options:
the same verdict and the same figures (mean, RMS, PSNR, max error and its
pixel, pixels over warn and fail) to within idiff's printed rounding.

usage: diff_vs_idiff_test.py VKPHONG_BINARY REPO_ROOT
Exit 0: all agree; 1: a disagreement; 77: idiff or oiiotool not installed (skip).
Pairs: goldens of tests/goldens (real renders) and small images made with
oiiotool (edge cases: sub-threshold, relative, hard limits, allowances).
"""
import concurrent.futures
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

BIN, ROOT = sys.argv[1], sys.argv[2]
if not shutil.which("idiff") or not shutil.which("oiiotool"):
    print("SKIP: idiff/oiiotool not installed (Debian package openimageio-tools; tools/setup.sh installs it)")
    sys.exit(77)

G = os.path.join(ROOT, "tests", "goldens", "scenes")
tmp = tempfile.mkdtemp()
checked = 0


def die(msg):
    print("FAIL: " + msg)
    sys.exit(1)


# Every made image in one oiiotool run (each run costs ~0.6 s of start-up).
made = [
    ("a.exr", ["--pattern", "constant:color=1.0,0.5,0.0", "2x1", "3"]),
    ("b.exr", ["--pattern", "constant:color=1.05,0.52,0.001", "2x1", "3"]),
    ("g1.exr", ["--pattern", "fill:left=0,0,0:right=1,1,1", "10x3", "3"]),
    ("g2.exr", ["--pattern", "fill:left=0,0,0:right=1.1,1.1,1.1", "10x3", "3"]),
    ("n1.exr", ["--pattern", "noise:type=uniform:min=0:max=1:seed=1", "64x48", "4"]),
    ("n2.exr", ["--pattern", "noise:type=uniform:min=0:max=1:seed=1", "64x48", "4",
                "--pattern", "noise:type=gaussian:mean=0:stddev=0.01:seed=7", "64x48", "4", "--add"]),
    ("s.exr", ["--pattern", "constant:color=1,1,1", "3x3", "3"]),
    ("c2.exr", ["--pattern", "constant:color=1,1", "2x1", "2"]),
]
command = ["oiiotool"]
for name, args in made:
    command += args + ["-d", "float", "-o", os.path.join(tmp, name)]
subprocess.run(command, check=True)
probe_a, probe_b, grad_a, grad_b, noise_a, noise_b, small, two = [os.path.join(tmp, n) for n, _ in made]

pairs = [
    (os.path.join(G, "default-phong-phong.exr"), os.path.join(G, "default-phong-blinn.exr")),
    (os.path.join(G, "default-flat-phong.exr"), os.path.join(G, "default-gouraud-phong.exr")),
    (os.path.join(G, "shading_compare-gouraud-phong.exr"), os.path.join(G, "shading_compare-phong-phong.exr")),
    (os.path.join(G, "default-phong-phong.exr"), os.path.join(G, "default-phong-phong.exr")),
    (probe_a, probe_b),
    (grad_a, grad_b),
    (noise_a, noise_b),
]
# (vkphong options, idiff options)
option_sets = [
    ([], []),
    (["--fail", "0.01"], ["-fail", "0.01"]),
    (["--fail", "0.01", "--fail-percent", "5"], ["-fail", "0.01", "-failpercent", "5"]),
    (["--fail", "0.02", "--fail-percent", "30"], ["-fail", "0.02", "-failpercent", "30"]),
    (["--fail", "0.001", "--fail-percent", "100", "--hard-fail", "0.3"],
     ["-fail", "0.001", "-failpercent", "100", "-hardfail", "0.3"]),
    (["--fail", "0.01", "--fail-relative", "0.1"], ["-fail", "0.01", "-failrelative", "0.1"]),
    (["--fail", "0.01", "--relative", "0.045"], ["-fail", "0.01", "-failrelative", "0.045", "-warnrelative", "0.045"]),
    (["--fail", "0.1", "--warn", "0.01", "--warn-percent", "1"], ["-fail", "0.1", "-warn", "0.01", "-warnpercent", "1"]),
    (["--fail", "0.01", "--allow-failures", "10"], ["-fail", "0.01", "-allowfailures", "10"]),
    (["--fail", "0.01", "--fail-percent", "100", "--hard-warn", "0.02"],
     ["-fail", "0.01", "-failpercent", "100", "-hardwarn", "0.02"]),
]


def parse_idiff(text):
    out = {}
    for key, pat in [("mean_error", r"Mean error = (\S+)"), ("rms_error", r"RMS error = (\S+)"),
                     ("psnr", r"Peak SNR = (\S+)"), ("max_error", r"Max error\s+= (\S+)")]:
        m = re.search(pat, text)
        if not m:
            die("cannot parse idiff output:\n" + text)
        out[key] = float(m.group(1))
    m = re.search(r"Max error\s+= \S+ @ \((\d+), (\d+), (\w+)\)", text)
    out["max_pixel"] = (int(m.group(1)), int(m.group(2)), m.group(3)) if m else None
    counts = re.findall(r"(\d+) pixels \(\S+%\) over (\S+)", text)
    out["warn_pixels"], out["fail_pixels"] = int(counts[0][0]), int(counts[1][0])
    out["verdict"] = text.strip().splitlines()[-1].strip()
    return out


def close(ours, theirs):
    if ours is None:  # JSON null: infinite
        return math.isinf(theirs)
    if math.isinf(theirs):
        return False
    # idiff prints 6 significant digits (std::cout default precision).
    return abs(ours - theirs) <= 1e-5 * max(abs(theirs), 1e-12) + 1e-12


def check(job):
    a, b, ours_opts, idiff_opts = job
    what = "%s vs %s with %s" % (os.path.basename(a), os.path.basename(b), " ".join(ours_opts) or "defaults")
    ref = subprocess.run(["idiff", "-v", *idiff_opts, a, b], capture_output=True, text=True)
    theirs = parse_idiff(ref.stdout)
    run = subprocess.run([BIN, "diff", a, b, *ours_opts, "--json", "-"], capture_output=True, text=True)
    if run.returncode not in (0, 1):
        return "%s: vkphong diff exit %d: %s" % (what, run.returncode, run.stderr)
    ours = json.loads(run.stdout)
    want = {"PASS": "pass", "WARNING": "warn", "FAILURE": "fail"}[theirs["verdict"]]
    if ours["verdict"] != want:
        return "%s: verdict %s, idiff says %s" % (what, ours["verdict"], theirs["verdict"])
    if run.returncode != (1 if want == "fail" else 0):
        return "%s: exit %d for verdict %s" % (what, run.returncode, want)
    if ref.returncode != {"pass": 0, "warn": 1, "fail": 2}[want]:
        return "%s: idiff exit %d does not match its verdict" % (what, ref.returncode)
    for key in ("mean_error", "rms_error", "psnr", "max_error"):
        if not close(ours[key], theirs[key]):
            return "%s: %s %s, idiff %s" % (what, key, ours[key], theirs[key])
    for key in ("warn_pixels", "fail_pixels"):
        if ours[key] != theirs[key]:
            return "%s: %s %d, idiff %d" % (what, key, ours[key], theirs[key])
    if theirs["max_pixel"]:
        mp = ours["max_pixel"]
        if (mp["x"], mp["y"], mp["channel"]) != theirs["max_pixel"]:
            return "%s: max at %s, idiff %s" % (what, mp, theirs["max_pixel"])
    return want


# idiff takes ~0.7 s to start, so not every pair meets every option set: every
# pair with the defaults, and each option set with two pairs in turn (both
# real renders and made images), two at a time.
jobs = [(a, b, [], []) for a, b in pairs]
for i, (ours_opts, idiff_opts) in enumerate(option_sets[1:]):
    for k in (i, i + 3):
        a, b = pairs[k % len(pairs)]
        jobs.append((a, b, ours_opts, idiff_opts))
verdicts = {}
with concurrent.futures.ThreadPoolExecutor(2) as pool:
    for outcome in pool.map(check, jobs):
        if outcome not in ("pass", "warn", "fail"):
            die(outcome)
        verdicts[outcome] = verdicts.get(outcome, 0) + 1
        checked += 1
# The matrix must exercise every verdict, or it proves less than it seems.
if sorted(verdicts) != ["fail", "pass", "warn"]:
    die("the comparisons gave only these verdicts: %s" % verdicts)

# Where vkphong refuses and idiff compares anyway (documented in docs/regression.md):
# different sizes and different channels are exit 2 (cannot compare) for vkphong.
for b, why in [(small, "different sizes"), (two, "different channels"), (os.path.join(tmp, "none.exr"), "cannot read")]:
    run = subprocess.run([BIN, "diff", probe_a, b], capture_output=True, text=True)
    lines = run.stderr.strip().splitlines()
    if run.returncode != 2 or len(lines) != 1 or why not in lines[0]:
        die("%s: exit %d, stderr %r (want exit 2 and one line with %r)" % (why, run.returncode, run.stderr, why))
    ref = subprocess.run(["idiff", probe_a, b], capture_output=True, text=True)
    if ref.returncode == 0:
        die("%s: idiff passed" % why)
    checked += 1

shutil.rmtree(tmp)
print("ok: %d comparisons agree with idiff %s; verdicts %s" % (checked, subprocess.run(["idiff", "--version"], capture_output=True, text=True).stdout.strip(), verdicts))
