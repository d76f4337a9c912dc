#!/usr/bin/env python3
"""tools/peer_bench.py without X, glmark2 or a device: the glmark2/vkmark result
parsers on sample outputs (tests/data/peers), the glmark2 shading scene written for
a small GLB (camera framing, light, material), and the report's medians and ratio.

usage: peer_bench_test.py SOURCE_DIR
"""

import json
import math
import os
import struct
import sys
import tempfile

source = sys.argv[1]
sys.path.insert(0, os.path.join(source, "tools"))
import peer_bench  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


data = os.path.join(source, "tests", "data", "peers")

# glmark2 2023.01, captured: two result lines among banners and GLX warnings.
g = peer_bench.parse_results(open(os.path.join(data, "glmark2-2023.01-bunny.txt")).read())
check(len(g) == 2, f"glmark2 sample: 2 results, got {len(g)}")
if len(g) == 2:
    check(g[0]["scene"] == "shading" and g[0]["options"] == {"duration": "1", "model": "bunny", "shading": "gouraud"},
          f"glmark2 options {g[0]}")
    check(g[0]["fps"] == 14 and close(g[0]["frame_ms"], 72.563), f"glmark2 gouraud numbers {g[0]}")
    check(g[1]["options"]["shading"] == "phong" and close(g[1]["frame_ms"], 98.206), f"glmark2 phong {g[1]}")

# vkmark's format (written from its source): no model option.
v = peer_bench.parse_results(open(os.path.join(data, "vkmark-format.txt")).read())
check([r["options"] for r in v] == [{"shading": "gouraud"}, {"shading": "phong"}], f"vkmark options {v}")
check([r["frame_ms"] for r in v] == [6.024, 7.463], f"vkmark frame times {v}")

# Lines that are not results are ignored; a zero-FPS result is an error, not a number.
check(peer_bench.parse_results("[shading] <default>: FPS: 458 FrameTime: 2.188 ms\nScore: 3\n")[0]["frame_ms"] == 2.188,
      "default-options line")
check(peer_bench.parse_results("glmark2 Score: 457\n** FPS: 3 FrameTime: 1 ms\n") == [], "non-result parsed")
for bad in ("[shading] shading=phong: FPS: 0 FrameTime: inf ms", "[shading] FPS: x FrameTime: 1 ms",
            "[shading] shading=phong: FPS: 0 FrameTime: 0.000 ms"):
    try:
        peer_bench.parse_results(bad + "\n")
        check(False, f"accepted {bad!r}")
    except ValueError:
        pass


def tiny_glb(path, lo, hi):
    """Two triangles spanning the box lo..hi (positions and indices, assimp's layout)."""
    pos = [lo, [hi[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]], [lo[0], hi[1], lo[2]]]
    pbytes = b"".join(struct.pack("<3f", *p) for p in pos)
    ibytes = struct.pack("<6I", 0, 1, 2, 0, 2, 3)
    doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(pbytes) + len(ibytes)}],
           "bufferViews": [{"buffer": 0, "byteLength": len(pbytes)},
                           {"buffer": 0, "byteOffset": len(pbytes), "byteLength": len(ibytes)}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": lo, "max": hi},
                         {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},  # a NORMAL to drop
                         {"bufferView": 1, "componentType": 5125, "count": 6, "type": "SCALAR"}],
           "meshes": [{"primitives": [{"mode": 4, "indices": 2, "attributes": {"POSITION": 0, "NORMAL": 1}}]}],
           "nodes": [{"matrix": [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1], "mesh": 0}],
           "scenes": [{"nodes": [0]}]}
    j = json.dumps(doc).encode()
    j += b" " * (-len(j) % 4)
    b = pbytes + ibytes
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(j) + 8 + len(b)))
        f.write(struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(b), 0x004E4942) + b)


with tempfile.TemporaryDirectory() as tmp:
    lo, hi = [-2.0, -1.0, -1.0], [2.0, 1.0, 3.0]
    tiny_glb(os.path.join(tmp, "m.glb"), lo, hi)
    peer_bench.write_scenes(os.path.join(tmp, "m.glb"), tmp, "m")
    r = math.dist(lo, hi) / 2  # sqrt(16+4+16)/2 = 3
    for shading in ("gouraud", "phong"):
        s = json.load(open(os.path.join(tmp, f"m-{shading}.gltf")))
        cam = s["cameras"][0]["perspective"]
        eye = s["nodes"][0]["translation"]
        # glmark2: translate(-c - (0, 0, 2 + r)), fovy 2 atan(r / (2 + r)), near 2, far 2 + 2r.
        check(eye == [0.0, 0.0, 1.0 + 2.0 + 3.0], f"{shading}: eye {eye}")
        check(close(cam["yfov"], 2 * math.atan(3.0 / 5.0)) and cam["znear"] == 2.0 and cam["zfar"] == 8.0,
              f"{shading}: camera {cam}")
        check("rotation" not in s["nodes"][0] and "matrix" not in s["nodes"][2], f"{shading}: transforms")
        check(s["meshes"][0]["primitives"][0]["attributes"] == {"POSITION": 0} and len(s["accessors"]) == 2
              and s["meshes"][0]["primitives"][0]["indices"] == 1, f"{shading}: NORMAL not dropped")
        mc = s["materials"][0]["extensions"]["KHR_materials_common"]
        check(mc["values"]["diffuse"] == [0.0, 0.0, 1.0], f"{shading}: diffuse")
        light = s["extensions"]["KHR_lights_punctual"]["lights"][0]
        if shading == "gouraud":
            # The node's local -Z must travel from the light: +Z turned onto normalize(20, 20, 10).
            x, y, z, w = s["nodes"][1]["rotation"]
            zx = 2 * (x * z + w * y)
            zy = 2 * (y * z - w * x)
            zz = 1 - 2 * (x * x + y * y)
            check(all(close(a, b, 1e-12) for a, b in zip((zx, zy, zz), (2 / 3, 2 / 3, 1 / 3))),
                  f"gouraud: light +Z {(zx, zy, zz)}")
            check(light["type"] == "directional" and mc["technique"] == "LAMBERT", "gouraud: light/technique")
        else:
            check(s["nodes"][1]["translation"] == [0.0, 1.0, 6.0], f"phong: light at {s['nodes'][1]}")
            check(light["type"] == "point" and light["intensity"] == 0.8
                  and light["extras"]["attenuation"] == [1.0, 0.0, 0.0], f"phong: light {light}")
            check(mc["technique"] == "PHONG" and mc["values"]["shininess"] == 100.0
                  and s["scenes"][0]["extras"]["ambient"] == [0.1, 0.1, 0.1], f"phong: material {mc}")
    check(open(os.path.join(tmp, "m.bin"), "rb").read()[:12] == struct.pack("<3f", *lo), "bin copied")

    # Report: medians over rounds and the ratio to the faster peer.
    res = os.path.join(tmp, "results")
    os.makedirs(res)
    for i, (gl, vk) in enumerate([(10.0, 6.0), (12.0, 9.0), (11.0, 7.0)]):
        open(os.path.join(res, f"glmark2-r{i}-cat.txt"), "w").write(
            f"[shading] duration=5:model=cat:shading=phong: FPS: 90 FrameTime: {gl} ms\n")
        run = {"scene": "/x/cat-phong.gltf", "shading": "phong", "triangles": 14348, "vertex_cache_optimised": False,
               "cpu_ms": {"median": vk}, "gpu_ms": {"median": vk - 1}, "vs_invocations": 7340,
               "fs_invocations": 100, "covered_pixels": 90}
        json.dump({"runs": [run]}, open(os.path.join(res, f"vkphong-r{i}-cat-phong.json"), "w"))
    open(os.path.join(res, "vkmark-r0-cat.txt"), "w").write("[shading] shading=phong: FPS: 100 FrameTime: 10.5 ms\n")
    table = peer_bench.report(res)
    row = [l for l in table.splitlines() if l.startswith("| cat (14,348) | phong")]
    check(len(row) == 1, f"report row missing:\n{table}")
    if row:
        cells = [c.strip() for c in row[0].split("|")[1:-1]]
        # glmark2 median 11, vkmark 10.5 (the faster), vkphong median 7 -> 0.67, met.
        check(cells[2:] == ["11.00", "10.50", "7.00", "6.00", "-", "0.67", "met"], f"report cells {cells}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("peer_bench: all checks passed")
