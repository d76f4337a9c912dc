#!/usr/bin/python3
"""tools/bench_fit.py on synthetic bench JSON whose answer is known: the fit must
recover the coefficients that generated the times, and the frontier must pick,
per error budget, the fastest model that meets it (not the fastest overall).

usage: bench_fit_script_test.py SOURCE_DIR      (exit 77: numpy missing)
"""
import importlib.util
import io
import json
import os
import sys
import tempfile
from contextlib import redirect_stdout

try:
    import numpy  # noqa: F401
except ImportError:
    print("skip: python3-numpy is not installed (tools/setup.sh installs it)")
    sys.exit(77)

spec = importlib.util.spec_from_file_location("bench_fit", os.path.join(sys.argv[1], "tools", "bench_fit.py"))
bench_fit = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench_fit)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(shading, v, f, lights, ms, p99, scene="sphere:2000"):
    return {"scene": scene, "shading": shading, "width": 640, "height": 480, "lights": lights,
            "vs_invocations": v, "fs_invocations": f, "triangles": v // 3, "gpu_ms": {"median": ms},
            "errors": [{"reference": "phong-fp64-mesh", "p99_rel": p99, "rmse": p99 / 3, "max_rel": p99 * 2}]}


# The fit: times generated exactly by t = 2 + 1e-5 V + 3e-7 F L.
t0, a, b = 2.0, 1e-5, 3e-7
runs = [run("gouraud", v, f, l, t0 + a * v + b * f * l, 0.1)
        for v, f, l in ((600, 2e5, 1), (6e4, 2e5, 2), (6e5, 3e5, 4), (6e6, 4e5, 1), (1e5, 1e6, 8), (3e5, 5e4, 16))]
beta, res, _ = bench_fit.fit(runs, extended=False)
check(abs(beta[0] - t0) < 1e-9 * t0 and abs(beta[1] - a) < 1e-9 * a and abs(beta[2] - b) < 1e-9 * b,
      f"fit recovers (t0, a, b) = {(t0, a, b)}: got {tuple(beta)}")
check(max(abs(res)) < 1e-9, f"residuals of an exact model are 0: {res}")

# The frontier: one scene, four models with known time and error.
scene = [run("flat", 1, 1, 1, 5.0, 0.30), run("gouraud", 1, 1, 1, 8.0, 0.04),
         run("hybrid", 1, 1, 1, 12.0, 0.004), run("phong", 1, 1, 1, 40.0, 1e-6)]
lines = bench_fit.frontier(scene, "phong-fp64-mesh")
check(len(lines) == 1, f"one group: {lines}")
picks = dict(p.split(": ") for p in lines[0].split(" | ")[1:])
expect = {"0.001": "phong 40.0 ms", "0.01": "hybrid 12.0 ms", "0.05": "gouraud 8.0 ms", "0.1": "gouraud 8.0 ms",
          "0.25": "gouraud 8.0 ms"}
check(picks == expect, f"frontier picks {picks}, expected {expect}")
check(bench_fit.present(scene) == ["flat", "gouraud", "phong", "hybrid"],
      f"models in enum order: {bench_fit.present(scene)}")
# A budget nothing meets says so.
lines = bench_fit.frontier([run("flat", 1, 1, 1, 5.0, 0.5)], "phong-fp64-mesh")
check("0.25: none" in lines[0], f"an unmet budget reads 'none': {lines}")

# Across meshes: a fine Gouraud mesh beats Phong on a coarse one for the same budget;
# per mesh, the two scenes stay apart.
meshes = [run("phong", 1, 1, 1, 30.0, 0.008, "sphere:200"), run("gouraud", 1, 1, 1, 6.0, 0.2, "sphere:200"),
          run("gouraud", 1, 1, 1, 12.0, 0.009, "sphere:20000"), run("phong", 1, 1, 1, 50.0, 0.0005, "sphere:20000")]
lines = bench_fit.frontier(meshes, "phong-fp64-mesh", across_meshes=True)
check(len(lines) == 1 and lines[0].startswith("sphere 640x480"), f"one family: {lines}")
picks = dict(p.split(": ") for p in lines[0].split(" | ")[1:])
check(picks["0.01"] == "gouraud on sphere:20000 12.0 ms" and picks["0.001"] == "phong on sphere:20000 50.0 ms"
      and picks["0.25"] == "gouraud on sphere:200 6.0 ms", f"across-mesh picks {picks}")
check(len(bench_fit.frontier(meshes, "phong-fp64-mesh")) == 2, "per mesh: two groups")

# The command line end to end on a file, with the plots when matplotlib is there.
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "bench.json")
    json.dump({"runs": runs + scene}, open(path, "w"))
    out = io.StringIO()
    with redirect_stdout(out):
        bench_fit.main([path])
    text = out.getvalue()
    check("gouraud  t0 + a*V + b*F*L" in text and "frontier" in text, f"report lines:\n{text}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("bench_fit.py: fit and frontier as expected")
