#!/usr/bin/env python3
"""The tables of docs/shading-fast-phong.md from a `vkphong bench sphere
--sweep tessellation=... --shading phong,fast-phong,gouraud` JSON: per sweep
point the largest triangle edge on screen in pixels, each model's error
against Phong on the same mesh (fp64) and against the exact sphere, and the
GPU medians with their ratios. Given several JSONs of the same sweep
(repeats on a noisy machine), the error table is the first's (errors are
deterministic) and the cost table gives, per point, the median over the
runs of each model's GPU median and of the per-run ratios, with the ratios'
range.

Edge length: the procedural UV sphere (renderer/bench/procedural.cpp) has
`stacks` = lround(0.5 + sqrt(0.25 + T/4)) rings and about 2 x stacks slices,
so an edge at the centre of its disc (the equator, facing the camera) spans
pi R / stacks pixels (2 pi R / slices along it), R = sqrt(covered_pixels / pi)
the disc's radius.
Triangles elsewhere on the disc are foreshortened: smaller on screen.

usage: tools/fast_phong_table.py docs/bench-data/fast-phong.json [REPEAT.json...]
"""
import json
import math
import sys
from statistics import median


def edge_pixels(run):
    target = float(run["sweep"]["value"]) if run.get("sweep") else float(run["triangles"])
    t = max(target, 20.0)
    stacks = max(2, math.floor(1.0 + math.sqrt(0.25 + t / 4.0)))  # C's lround(0.5 + ...)
    slices = max(3, math.floor(0.5 + t / (2.0 * (stacks - 1))))
    radius = math.sqrt(run["covered_pixels"] / math.pi)
    return max(math.pi * radius / stacks, 2.0 * math.pi * radius / slices)


def error(run, reference):
    for e in run["errors"]:
        if e["reference"] == reference:
            return e
    return None


def by_point(path):
    points = {}
    for r in json.load(open(path))["runs"]:
        points.setdefault(r["triangles"], {})[r["shading"]] = r
    return points


def main(paths):
    repeats = [by_point(p) for p in paths]
    points = repeats[0]
    print("| triangles | edge px | fast-phong vs Phong: p99 rel | max rel | rmse | Gouraud vs Phong: p99 rel | max rel "
          "| fast-phong vs exact: rmse | Phong vs exact: rmse | Gouraud vs exact: rmse |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for t in sorted(points):
        p = points[t]
        f, g, ph = p.get("fast-phong"), p.get("gouraud"), p.get("phong")
        if not (f and g and ph):
            continue
        fm, gm = error(f, "phong-fp64-mesh"), error(g, "phong-fp64-mesh")
        fe, pe, ge = error(f, "exact-sphere"), error(ph, "exact-sphere"), error(g, "exact-sphere")
        print(f"| {t:,} | {edge_pixels(f):.1f} | {fm['p99_rel']:.3g} | {fm['max_rel']:.3g} | {fm['rmse']:.3g} "
              f"| {gm['p99_rel']:.3g} | {gm['max_rel']:.3g} | {fe['rmse']:.3g} | {pe['rmse']:.3g} | {ge['rmse']:.3g} |")
    print()
    print(f"| triangles | Phong ms | fast-phong ms | Gouraud ms | fast-phong / Phong | fast-phong / Gouraud "
          f"| gs invocations | gs primitives | fs invocations |   (medians over {len(repeats)} run(s); ratio ranges)")
    print("|---|---|---|---|---|---|---|---|---|")
    gpu = lambda r: r["gpu_ms"]["median"]
    for t in sorted(points):
        runs = [rep[t] for rep in repeats if all(m in rep.get(t, {}) for m in ("phong", "fast-phong", "gouraud"))]
        if not runs:
            continue
        ph = [gpu(p["phong"]) for p in runs]
        f = [gpu(p["fast-phong"]) for p in runs]
        g = [gpu(p["gouraud"]) for p in runs]
        rp = [a / b for a, b in zip(f, ph)]
        rg = [a / b for a, b in zip(f, g)]
        span = lambda r: f" ({min(r):.2f}-{max(r):.2f})" if len(r) > 1 else ""
        fr = runs[0]["fast-phong"]
        print(f"| {t:,} | {median(ph):.1f} | {median(f):.1f} | {median(g):.1f} | {median(rp):.2f}{span(rp)} "
              f"| {median(rg):.2f}{span(rg)} | {fr.get('gs_invocations', 0):,} | {fr.get('gs_primitives', 0):,} "
              f"| {fr['fs_invocations']:,} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: tools/fast_phong_table.py BENCH.json [REPEAT.json...]")
    main(sys.argv[1:])
