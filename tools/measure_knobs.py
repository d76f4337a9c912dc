#!/usr/bin/env python3
"""Lavapipe's knobs measured with vkphong bench (docs/lavapipe-knobs.md).

Each knob's settings are run as separate bench invocations, alternated round by
round (A B C A B C ...) so that every setting sees the same machine noise; a
cell is the median over rounds of each invocation's median GPU time (and the
min-max of those medians). Raw JSON goes to OUTDIR.

  tools/measure_knobs.py threads|format|msaa [--rounds N] [--frames N] [--out DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(os.environ.get("VKPHONG_BUILD_DIR", os.path.join(ROOT, "build")), "vkphong")
SCENES = [os.path.join(ROOT, "scenes", "default.gltf"), "sphere"]  # sphere = 20,000 triangles, 4 lights

# Per knob: (label, extra bench arguments, extra environment).
KNOBS = {
    "threads": [("LP_NUM_THREADS=%s" % t, [], {"LP_NUM_THREADS": t}) for t in ("1", "2", "4", "8")]
               + [("default (unset)", [], {})],
    "format": [("rgba32f", ["--color-format", "rgba32f"], {}), ("rgba16f", ["--color-format", "rgba16f"], {})],
    "msaa": [("1 sample", ["--samples", "1"], {}), ("4 samples", ["--samples", "4"], {})],
}


def run(label, args, env, scene, a, tag, rnd):
    out = os.path.join(a.out, "%s-%s-%s-r%d.json" % (a.knob, tag, os.path.basename(scene).split(".")[0], rnd))
    e = dict(os.environ)
    e.pop("LP_NUM_THREADS", None)
    e.update(env)
    cmd = [BIN, "bench", scene, "--size", "1920x1080", "--frames", str(a.frames), "--warmup", "2", "--quiet",
           "--json", out] + args + ([] if a.error else ["--no-error"])
    subprocess.run(cmd, check=True, env=e, stdout=subprocess.DEVNULL)
    return json.load(open(out))["runs"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("knob", choices=sorted(KNOBS))
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--frames", type=int, default=7)
    p.add_argument("--error", action="store_true", help="also compute the error (slower)")
    p.add_argument("--out", default="/tmp/knobs")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    settings = KNOBS[a.knob]
    # cells[(scene, shading, label)] = [median per round]; errors likewise (last round)
    cells, errors = {}, {}
    for rnd in range(a.rounds):
        for scene in SCENES:
            for i, (label, args, env) in enumerate(settings):
                for r in run(label, args, env, scene, a, str(i), rnd):
                    key = (r["scene"], r["shading"], label)
                    cells.setdefault(key, []).append(r["gpu_ms"]["median"])
                    if r["error"]:
                        errors[key] = r["error"]["rmse"]
        print("round %d/%d done" % (rnd + 1, a.rounds), file=sys.stderr)
    labels = [s[0] for s in settings]
    print("| scene | shading | " + " | ".join(labels) + " |")
    print("|---|---|" + "---|" * len(labels))
    for scene, shading in dict.fromkeys((k[0], k[1]) for k in cells):
        row = []
        for label in labels:
            v = cells[(scene, shading, label)]
            cell = "%.1f (%.1f-%.1f)" % (statistics.median(v), min(v), max(v))
            if (scene, shading, label) in errors:
                cell += " rmse %.3g" % errors[(scene, shading, label)]
            row.append(cell)
        print("| %s | %s | %s |" % (os.path.basename(scene), shading, " | ".join(row)))
    # Ratios against the first setting, per round (the same round's invocations ran back to back).
    print()
    print("| scene | shading | " + " | ".join("%s / %s" % (l, labels[0]) for l in labels[1:]) + " |")
    print("|---|---|" + "---|" * (len(labels) - 1))
    for scene, shading in dict.fromkeys((k[0], k[1]) for k in cells):
        base = cells[(scene, shading, labels[0])]
        row = []
        for label in labels[1:]:
            ratios = [x / b for x, b in zip(cells[(scene, shading, label)], base)]
            row.append("%.2f (%.2f-%.2f)" % (statistics.median(ratios), min(ratios), max(ratios)))
        print("| %s | %s | %s |" % (os.path.basename(scene), shading, " | ".join(row)))


if __name__ == "__main__":
    main()
