#!/usr/bin/env python3
"""Checks --shading auto --error-budget E on scenes it was not fitted on.

Per scene: renders the reference (Phong, fp64), each single model, and auto;
measures each one's mean HDR-FLIP against the reference (vkphong diff --metric
flip) and its GPU draw time (render --timings, the median of --runs renders);
the verdict holds when auto's FLIP <= E and its time <= 1.1 x that of the
fastest single model whose FLIP <= E.

usage: auto_check.py VKPHONG BUDGET SCENE... [--size WxH] [--runs N]
"""
import json, os, re, statistics, subprocess, sys, tempfile

MODELS = ["flat", "gouraud", "phong", "hybrid", "fast-phong", "reduced-normals"]


def render(vk, scene, out, size, extra):
    p = subprocess.run([vk, "render", scene, "-o", out, "--size", size, "--timings"] + extra,
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(p.stderr.strip())
    m = re.search(r"gpu draw ([0-9.]+) ms", p.stderr)
    return float(m.group(1)), p.stderr


def flip_mean(vk, ref, test):
    p = subprocess.run([vk, "diff", ref, test, "--metric", "flip", "--json", "-", "--channels", "R,G,B"],
                       capture_output=True, text=True)
    return json.loads(p.stdout)["flip"]["mean"]


def check(vk, budget, scene, size, runs, tmp):
    ref = os.path.join(tmp, "ref.exr")
    render(vk, scene, ref, size, ["--shading", "phong", "--precision", "fp64"])
    rows = {}
    for name, extra in [(m, ["--shading", m]) for m in MODELS] + \
                       [("auto", ["--shading", "auto", "--error-budget", str(budget), "--explain"])]:
        out = os.path.join(tmp, name + ".exr")
        times, log = [], ""
        for _ in range(runs):
            t, log = render(vk, scene, out, size, extra)
            times.append(t)
        rows[name] = (flip_mean(vk, ref, out), statistics.median(times), log)
    meeting = [(rows[m][1], m) for m in MODELS if rows[m][0] <= budget]
    fastest = min(meeting) if meeting else None
    f, t, log = rows["auto"]
    ok = f <= budget and (fastest is None or t <= 1.1 * fastest[0])
    picks = sorted(set(re.findall(r": ([a-z-]+), predicted FLIP", log)))
    print(f"{os.path.basename(scene)}: auto FLIP {f:.4g} (budget {budget}), {t:.2f} ms, picked {','.join(picks)}; "
          + (f"fastest single model within budget: {fastest[1]} {fastest[0]:.2f} ms; " if fastest else "no single model within budget; ")
          + " ".join(f"{m} {rows[m][0]:.4g}/{rows[m][1]:.2f}ms" for m in MODELS)
          + f" -> {'HOLDS' if ok else 'FAILS'}")
    return ok


def main():
    args = sys.argv[1:]
    size, runs = "640x480", 3
    if "--size" in args:
        i = args.index("--size"); size = args[i + 1]; del args[i:i + 2]
    if "--runs" in args:
        i = args.index("--runs"); runs = int(args[i + 1]); del args[i:i + 2]
    vk, budget, scenes = args[0], float(args[1]), args[2:]
    held = 0
    with tempfile.TemporaryDirectory() as tmp:
        for s in scenes:
            held += check(vk, budget, s, size, runs, tmp)
    print(f"held on {held} of {len(scenes)} scenes")


if __name__ == "__main__":
    main()
