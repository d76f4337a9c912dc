#!/usr/bin/env python3
"""Lavapipe's knobs measured with vkphong bench (docs/lavapipe-knobs.md).

Each knob's settings are run as separate bench invocations, alternated round by
round (A B C A B C ...) so that every setting sees the same machine noise; a
cell is the median over rounds of each invocation's median GPU (and CPU
submit->fence) time, with the min-max of those medians. The ratio table divides,
round by round, each setting's median by the first setting's median of the same
round (they ran back to back). The error (vs the exact sphere and vs the fp64
mesh Phong, both drawn RGBA32F, 1 sample) is computed in round 1 only (it does
not depend on the machine's load). `uptime`'s load averages are recorded before
every invocation. Raw bench JSON goes to OUT; the summary to --summary.

  tools/measure_knobs.py threads|format|msaa [--rounds N] [--frames N] [--scenes S,..]
                         [--shading LIST] [--out DIR] [--summary FILE.json]
  tools/measure_knobs.py size|samples [--rounds N] [--frames N] [--scenes S] ...
        (size: --sweep size=480x270,960x540,1920x1080,3840x2160;
         samples: --sweep samples=1,4,16,64 -- a distributed light's samples, not MSAA)

Environment: VKPHONG (the binary; else $VKPHONG_BUILD_DIR/vkphong, else build/vkphong).
Use /usr/bin/python3 (stdlib only, but the docs' plots need matplotlib).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("VKPHONG") or os.path.join(
    os.environ.get("VKPHONG_BUILD_DIR", os.path.join(ROOT, "build")), "vkphong")
MODELS = "flat,gouraud,phong,hybrid,reduced-normals"
# reduced-normals lights pixels in an rgba32f single-sample compute pass: it refuses both.
NO_REDUCED = "flat,gouraud,phong,hybrid"

# Per knob: (label, extra bench arguments, extra environment, shading list or None = --shading).
KNOBS = {
    "threads": [("default (unset)", [], {}, None)]
               + [("LP_NUM_THREADS=%s" % t, [], {"LP_NUM_THREADS": t}, None) for t in ("0", "1", "2", "4")],
    "format": [("rgba32f", ["--color-format", "rgba32f"], {}, None),
               ("rgba16f", ["--color-format", "rgba16f"], {}, NO_REDUCED)],
    "msaa": [("1 sample", ["--samples", "1"], {}, None),
             ("4 samples", ["--samples", "4"], {}, NO_REDUCED)],
    "size": [("sweep", ["--sweep", "size=480x270,960x540,1920x1080,3840x2160"], {}, None)],
    "samples": [("sweep", ["--sweep", "samples=1,4,16,64"], {}, None)],
}


def loadavg():
    with open("/proc/loadavg") as f:
        return [float(x) for x in f.read().split()[:3]]


def intersect(models, allowed):
    allowed = allowed.split(",")
    return ",".join(m for m in models.split(",") if m in allowed)


def run(setting, scene, a, idx, rnd, with_error):
    label, args, env, shading = setting
    shading = intersect(a.shading, shading) if shading else a.shading
    tag = scene.replace(":", "")
    out = os.path.join(a.out, "%s-%d-%s-r%d.json" % (a.knob, idx, tag, rnd))
    e = dict(os.environ)
    e.pop("LP_NUM_THREADS", None)
    e.update(env)
    cmd = [BIN, "bench", scene, "--shading", shading, "--frames", str(a.frames), "--warmup", "2",
           "--quiet", "--json", out] + args + ([] if with_error else ["--no-error"])
    if "--sweep" not in args or not args[args.index("--sweep") + 1].startswith("size="):
        cmd[3:3] = ["--size", a.size]
    load = loadavg()
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, env=e, stdout=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    runs = json.load(open(out))["runs"]
    return {"label": label, "round": rnd, "scene": scene, "command": " ".join(
        ["%s=%s" % kv for kv in env.items()] + cmd), "loadavg_before": load, "loadavg_after": loadavg(),
        "process_s": wall, "runs": [{
            "shading": r["shading"], "sweep": r["sweep"]["value"] if r.get("sweep") else None,
            "gpu_ms": r["gpu_ms"]["median"], "cpu_ms": r["cpu_ms"]["median"],
            "gpu_ms_min_max": [r["gpu_ms"]["min"], r["gpu_ms"]["max"]],
            "triangles": r["triangles"], "vs_invocations": r["vs_invocations"],
            "fs_invocations": r["fs_invocations"], "bytes_written": r["bytes_written"],
            "color_format": r.get("color_format"), "msaa_samples": r.get("msaa_samples"),
            "width": r["width"], "height": r["height"], "lights": r["lights"],
            "errors": r.get("errors") or []} for r in runs]}


def med(v):
    return "%.1f (%.1f-%.1f)" % (statistics.median(v), min(v), max(v)) if v else "-"


def err_cell(errs, ref):
    for e in errs:
        if e["reference"] == ref:
            return "%.3g / %.2g" % (e["rmse"], e["p99_rel"])
    return "-"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("knob", choices=sorted(KNOBS))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--size", default="1920x1080")
    p.add_argument("--scenes", default="sphere:20000,sphere:200000")
    p.add_argument("--shading", default=MODELS)
    p.add_argument("--no-error", action="store_true", help="skip the error (round 1 otherwise computes it)")
    p.add_argument("--out", default="/tmp/knobs")
    p.add_argument("--summary", help="write every invocation's medians, loads and commands here (JSON)")
    a = p.parse_args()
    if not os.access(BIN, os.X_OK):
        sys.exit("measure_knobs: error: %s is not an executable (set VKPHONG)" % BIN)
    os.makedirs(a.out, exist_ok=True)
    settings = KNOBS[a.knob]
    scenes = a.scenes.split(",")
    invocations = []
    for rnd in range(a.rounds):
        for scene in scenes:
            for i, setting in enumerate(settings):
                invocations.append(run(setting, scene, a, i, rnd, rnd == 0 and not a.no_error))
        print("round %d/%d done, load %s" % (rnd + 1, a.rounds, loadavg()), file=sys.stderr)
    if a.summary:
        with open(a.summary, "w") as f:
            json.dump({"knob": a.knob, "binary": BIN, "rounds": a.rounds, "frames": a.frames, "size": a.size,
                       "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                       "machine": "2 cores, shared with other agents' builds and benchmarks",
                       "invocations": invocations}, f, indent=1)
    # cells[(scene, shading, sweep, label)] = {"gpu": [..], "cpu": [..], "errors": [..]}
    cells = {}
    for inv in invocations:
        for r in inv["runs"]:
            c = cells.setdefault((inv["scene"], r["shading"], r["sweep"], inv["label"]),
                                 {"gpu": [], "cpu": [], "errors": [], "round": []})
            c["gpu"].append(r["gpu_ms"])
            c["cpu"].append(r["cpu_ms"])
            c["round"].append(inv["round"])
            if r["errors"]:
                c["errors"] = r["errors"]
    labels = [s[0] for s in settings]
    rows = list(dict.fromkeys((k[0], k[1], k[2]) for k in cells))
    loads = [inv["loadavg_before"][0] for inv in invocations]
    print("%d invocations, %d rounds interleaved; 1-min load average before each: median %.2f (%.2f-%.2f)"
          % (len(invocations), a.rounds, statistics.median(loads), min(loads), max(loads)))
    print()
    sweep = settings[0][0] == "sweep"
    head = "| scene | shading | " + ("%s | " % a.knob if sweep else "")
    print(head + " | ".join("%s GPU ms | %s CPU ms" % (l, l) for l in labels) + " |")
    print("|---|---|" + ("---|" if sweep else "") + "---|---|" * len(labels))
    for scene, shading, sw in rows:
        cols = []
        for label in labels:
            c = cells.get((scene, shading, sw, label))
            cols += [med(c["gpu"]), med(c["cpu"])] if c else ["refused", "refused"]
        print("| %s | %s | %s%s |" % (scene, shading, ("%s | " % sw) if sweep else "", " | ".join(cols)))
    if not sweep:
        print()
        print("GPU-time ratio to %s, per round (median, min-max):" % labels[0])
        print()
        print("| scene | shading | " + " | ".join(labels[1:]) + " |")
        print("|---|---|" + "---|" * (len(labels) - 1))
        for scene, shading, sw in rows:
            base = cells[(scene, shading, sw, labels[0])]
            cols = []
            for label in labels[1:]:
                c = cells.get((scene, shading, sw, label))
                if not c:
                    cols.append("refused")
                    continue
                b = dict(zip(base["round"], base["gpu"]))
                ratios = [x / b[r] for x, r in zip(c["gpu"], c["round"]) if r in b]
                cols.append("%.2f (%.2f-%.2f)" % (statistics.median(ratios), min(ratios), max(ratios)))
            print("| %s | %s | %s |" % (scene, shading, " | ".join(cols)))
    if any(c["errors"] for c in cells.values()):
        print()
        print("Error (round 1): RMSE / p99 rel vs exact-sphere; RMSE / p99 rel vs phong-fp64-mesh (RGBA32F, 1 sample):")
        print()
        print("| scene | shading | " + ("%s | " % a.knob if sweep else "") +
              " | ".join("%s exact | %s fp64 mesh" % (l, l) for l in labels) + " |")
        print("|---|---|" + ("---|" if sweep else "") + "---|---|" * len(labels))
        for scene, shading, sw in rows:
            cols = []
            for label in labels:
                c = cells.get((scene, shading, sw, label))
                errs = c["errors"] if c else []
                cols += [err_cell(errs, "exact-sphere"), err_cell(errs, "phong-fp64-mesh")] if c else ["refused"] * 2
            print("| %s | %s | %s%s |" % (scene, shading, ("%s | " % sw) if sweep else "", " | ".join(cols)))


if __name__ == "__main__":
    main()
