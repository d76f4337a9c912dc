#!/usr/bin/python3
"""Fit t ~ t0 + a*V + b*F*L (and t0 + a*V + c*V*L + b*F*L) per shading model over
the runs of one or more `vkphong bench --json` files (V = vs_invocations,
F = fs_invocations, L = lights, t = gpu_ms median), print the coefficients, the
residuals and the Gouraud/Phong crossover; the trade-off frontier (for each
error budget, the cheapest model that meets it, per scene); --plots DIR also
draws the plots (python3-matplotlib): time vs triangles (log-log), error vs
time (every model that has runs), time vs lights.

usage: tools/bench_fit.py A.json [B.json ...] [--plots DIR] [--reference exact-sphere|phong-fp64-mesh]
                          [--across-meshes]   (the frontier picks a model and a tessellation)
"""
import json
import sys

import numpy as np


# Every shading model vkphong has, in the order of its ShadingModel enum.
MODELS = ("flat", "gouraud", "phong", "hybrid", "fast-phong", "reduced-normals")
BUDGETS = (0.001, 0.01, 0.05, 0.1, 0.25)  # p99 relative error budgets of the frontier


def present(runs):
    return [m for m in MODELS if any(r["shading"] == m for r in runs)]


def error_of(run, reference):
    """The run's error against `reference`, or None (runs list every reference in "errors")."""
    for e in run.get("errors") or ([run["error"]] if run.get("error") else []):
        if e.get("reference") == reference:
            return e
    return None


def frontier(runs, reference, across_meshes=False):
    """Per scene, size and light count: for each budget, the fastest run whose p99 error meets it.
    across_meshes: scenes of one procedural family (sphere:200, sphere:2000, ...) form one
    group, so the pick is a model *and* a mesh (meaningful against the exact surface)."""
    groups = {}
    for r in runs:
        if r.get("pipeline") == "uber" or not error_of(r, reference):
            continue
        scene = r["scene"].split(":")[0] if across_meshes else r["scene"]
        groups.setdefault((scene, r["width"], r["height"], r["lights"]), []).append(r)
    lines = []
    for (scene, w, h, lights), rs in sorted(groups.items()):
        picks = []
        for budget in BUDGETS:
            ok = [r for r in rs if error_of(r, reference)["p99_rel"] <= budget]
            best = min(ok, key=lambda r: r["gpu_ms"]["median"]) if ok else None
            label = (best["shading"] + (f" on {best['scene']}" if across_meshes else "")) if best else ""
            picks.append(f"{budget:g}: " + (f"{label} {best['gpu_ms']['median']:.1f} ms" if best else "none"))
        lines.append(f"{scene} {w}x{h} {lights} lights | " + " | ".join(picks))
    return lines


def load(paths):
    runs = []
    for p in paths:
        runs += json.load(open(p))["runs"]
    return runs


def fit(runs, extended):
    x, y = [], []
    for r in runs:
        v, f, l = r["vs_invocations"], r["fs_invocations"], r["lights"]
        x.append([1.0, v, v * l, f * l] if extended else [1.0, v, f * l])
        y.append(r["gpu_ms"]["median"])
    x, y = np.array(x, float), np.array(y, float)
    scale = np.abs(x).max(axis=0)
    scale[scale == 0] = 1
    beta, *_ = np.linalg.lstsq(x / scale, y, rcond=None)
    beta /= scale
    res = y - x @ beta
    return beta, res, y


def option(argv, name, default):
    if name not in argv:
        return default, argv
    i = argv.index(name)
    return argv[i + 1], argv[:i] + argv[i + 2:]


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    plots, argv = option(argv, "--plots", None)
    reference, argv = option(argv, "--reference", "phong-fp64-mesh")
    across = "--across-meshes" in argv
    argv = [a for a in argv if a != "--across-meshes"]
    runs = load(argv)
    models = present(runs)
    fits = {}
    for model in models:
        rs = [r for r in runs if r["shading"] == model]
        for extended in (False, True):
            if len(rs) < (5 if extended else 4):
                continue
            beta, res, y = fit(rs, extended)
            fits[(model, extended)] = beta
            form = "t0 + a*V + c*V*L + b*F*L" if extended else "t0 + a*V + b*F*L"
            if extended:
                t0, a, c, b = beta
            else:
                (t0, a, b), c = beta, 0.0
            rel = np.abs(res) / y
            print(f"{model:8s} {form:26s} t0 {t0:8.3f} ms  a {a*1e6:8.2f} ns/V  c {c*1e6:7.3f} ns/(V*L)  "
                  f"b {b*1e6:7.3f} ns/(F*L)  rms residual {np.sqrt(np.mean(res**2)):.2f} ms, "
                  f"median |res|/t {np.median(rel)*100:.0f}%, max {rel.max()*100:.0f}% ({len(rs)} runs)")
            print("   residuals ms: " + " ".join(f"{v:+.1f}" for v in res))
    if ("gouraud", True) in fits and ("phong", True) in fits:
        g, p = fits[("gouraud", True)], fits[("phong", True)]
        for f, l in ((458216 * 2, 1), (979184, 4), (979184, 32)):
            slope = (g[1] + g[2] * l) - (p[1] + p[2] * l)
            offset = (p[0] - g[0]) + (p[3] - g[3]) * f * l
            if slope > 0 and offset > 0:
                print(f"crossover at F={f}, L={l}: Gouraud stops being cheaper at V = {offset/slope:.3g} vs invocations")
            else:
                print(f"crossover at F={f}, L={l}: none (Gouraud cheaper at every V > 0 under these fits)")
    print(f"frontier (p99 relative error vs {reference} <= budget: the fastest model"
          + (" and mesh" if across else "") + "):")
    for line in frontier(runs, reference, across):
        print("   " + line)
    if plots:
        import os
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        os.makedirs(plots, exist_ok=True)
        sweep = lambda r: (r.get("sweep") or {}).get("name")
        for name, xkey, fname, logx in (("tessellation", "triangles", "time_vs_triangles.png", True),
                                        ("lights", "lights", "time_vs_lights.png", True)):
            plt.figure()
            for model in models:
                rs = sorted([r for r in runs if sweep(r) == name and r["shading"] == model], key=lambda r: r[xkey])
                if rs:
                    plt.plot([r[xkey] for r in rs], [r["gpu_ms"]["median"] for r in rs], "o-", label=model)
            plt.xscale("log"); plt.yscale("log"); plt.xlabel(xkey); plt.ylabel("GPU ms (median)"); plt.legend()
            plt.savefig(os.path.join(plots, fname), dpi=100); plt.close()
        plt.figure()
        for model in models:
            rs = [r for r in runs if sweep(r) == "tessellation" and r["shading"] == model and error_of(r, reference)]
            plt.plot([r["gpu_ms"]["median"] for r in rs], [error_of(r, reference)["p99_rel"] for r in rs], "o-",
                     label=model)
        plt.xscale("log"); plt.yscale("log"); plt.xlabel("GPU ms (median)")
        plt.ylabel(f"p99 relative error vs {reference}")
        plt.legend(); plt.savefig(os.path.join(plots, "error_vs_time.png"), dpi=100); plt.close()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
