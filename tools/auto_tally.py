#!/usr/bin/env python3
"""Tallies `vkphong bench SCENE --error-budget E --json DIR/NAME-E.json` runs
(one file per scene and budget, E the last '-' field of the name): per budget,
how often --shading auto held (docs/bench.md, "How often it held").

Held: auto's mean FLIP against Phong in fp64 <= E, and its cost <= 1.1 x that
of the fastest single model whose FLIP <= E, the cost taken three ways:
  counts   the fitted cost model of docs/bench.md (t0 + a V + b F L) on each
           run's pipeline-statistics counts (V = vs_invocations, F =
           fs_invocations): deterministic, but a model. An auto frame with
           mixed picks is costed as the cheapest of its picks on its counts
           (a lower bound: marked "mixed").
  min      the fastest timed frame (GPU timestamps)
  median   the median frame (GPU timestamps)
  paired   the median over the rounds of auto's frame over the model's frame
           of the same round (bench draws every run's frames interleaved, a
           frame of each a round), against every model within E: bench's verdict

usage: auto_tally.py DIR [-v]
"""
import collections, glob, json, os, re, sys

COST = {"flat": (4.3, 28, 0.12), "gouraud": (3.9, 29, 0.12), "phong": (1.7, 22, 2.17), "hybrid": (8.4, 492, 1.82),
        "fast-phong": (10.0, 384, 0.36), "reduced-normals": (92.4, 25, 1.48)}  # t0 ms, a ns/V, b ns/(F L)


def counted_ms(run, model):
    t0, a, b = COST[model]
    return t0 + 1e-6 * (a * run["vs_invocations"] + b * run["fs_invocations"] * max(1, run["lights"]))


def flip(run):
    for e in run.get("errors", []):
        if e["reference"] == "phong-fp64-mesh":
            return e["flip_mean"]
    return 1.0


def tally(path):
    d = json.load(open(path))
    budget = float(re.search(r"-([0-9.]+)\.json$", path).group(1))
    auto = [r for r in d["runs"] if r["shading"] == "auto"][-1]
    models = [r for r in d["runs"] if r["shading"] != "auto"]
    within = [r for r in models if flip(r) <= budget]
    picks = re.search(r"picked ([a-z,-]+?),? decided", auto["auto_verdict"]).group(1).split(",")
    row = {"scene": os.path.basename(auto["scene"]), "budget": budget, "flip": flip(auto), "picks": picks}
    row["flip_ok"] = row["flip"] <= budget
    costs = {"counts": (min(counted_ms(auto, m) for m in picks), {r["shading"]: counted_ms(r, r["shading"]) for r in within})}
    for stat in ("min", "median"):
        costs[stat] = (auto["gpu_ms"][stat], {r["shading"]: r["gpu_ms"][stat] for r in within})
    def paired(r):
        ratios = sorted(a / max(b, 1e-9) for a, b in zip(auto["gpu_ms_frames"], r["gpu_ms_frames"]))
        return ratios[len(ratios) // 2] if ratios else 0.0
    costs["paired"] = (1.0, {r["shading"]: 1.0 / max(paired(r), 1e-9) for r in within})
    row["same"] = auto.get("auto_same_pipeline_as", "")
    for way, (mine, theirs) in costs.items():
        best = min(theirs.items(), key=lambda kv: kv[1]) if theirs else None
        row[way] = (best[0], mine / best[1]) if best else ("-", 0.0)
        row[way + "_ok"] = row["flip_ok"] and (best is None or mine <= 1.1 * best[1])
    return row


def main():
    rows = [tally(p) for p in sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))]
    by = collections.defaultdict(list)
    for r in rows:
        by[r["budget"]].append(r)
    for b in sorted(by):
        rs = by[b]
        print(f"E = {b}: {len(rs)} scenes; auto's FLIP <= E in {sum(r['flip_ok'] for r in rs)}; held by counts "
              f"{sum(r['counts_ok'] for r in rs)}, by fastest frames {sum(r['min_ok'] for r in rs)}, by medians "
              f"{sum(r['median_ok'] for r in rs)}, by the rounds' ratios {sum(r['paired_ok'] for r in rs)} "
              f"({sum(len(r['picks']) > 1 for r in rs)} mixed picks, {sum(bool(r['same']) for r in rs)} the same "
              f"pipeline as a single model's)")
    if "-v" in sys.argv:
        for r in rows:
            print(f"{r['scene']:36s} E={r['budget']:<6} FLIP {r['flip']:.4g} {'ok' if r['flip_ok'] else 'OVER'} "
                  f"picked {','.join(r['picks']):16s} counts x{r['counts'][1]:.2f} vs {r['counts'][0]}, "
                  f"min x{r['min'][1]:.2f} vs {r['min'][0]}, median x{r['median'][1]:.2f} vs {r['median'][0]}, "
                  f"rounds x{r['paired'][1]:.2f} vs {r['paired'][0]}{' (same pipeline)' if r['same'] else ''}")


if __name__ == "__main__":
    main()
