#!/usr/bin/env python3
"""Helpers of tools/peer-bench.sh: glmark2's shading scene as glTF, the peers'
result parsers, and the side-by-side table (docs/peers.md). Python 3 stdlib only.

  peer_bench.py scene MODEL.glb OUTDIR NAME   -> OUTDIR/NAME-gouraud.gltf, NAME-phong.gltf, NAME.bin
  peer_bench.py report RESULTS_DIR            -> the table (markdown) on stdout

The scene copies what glmark2 2023.01's SceneShading (src/scene-shading.cpp, shaders
light-basic.* and light-phong.*) draws, so that coverage and lighting match:
  - the model's raw coordinates (glmark2's 3ds/obj loaders apply no node transform;
    assimp's Z-up -> Y-up root matrix is therefore dropped), normals recomputed by
    vkphong's loader as the normalised sum of face normals (glmark2's
    Model::calculate_normals; NORMAL is left out on purpose);
  - camera on +Z at the bounding-box centre + (0, 0, 2 + r), r = half the box diagonal,
    yfov = 2 atan(r / (2 + r)), znear 2, zfar 2 + 2r, the viewport's aspect;
    glmark2 spins the model about Y at 36 deg/s, vkphong draws the rotation-0 pose;
  - gouraud: light-basic.vert, a directional light towards normalize(20, 20, 10) in eye
    space, colour 1, diffuse (0, 0, 1), no ambient, no specular (LAMBERT);
  - phong: light-phong.frag with num-lights=1, a point light at eye + (0, 1, 0) without
    attenuation, colour 0.8 (diffuse and specular), ambient 0.1 x 0.2, diffuse (0, 0, 1),
    specular 1, shininess 100, R.V highlights (PHONG).
Clear colour is black in both.
"""

import json
import math
import os
import re
import statistics
import struct
import sys

GLB_MAGIC = 0x46546C67
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942


def read_glb(path):
    """(json, bin bytes) of a binary glTF; raises ValueError on a malformed file."""
    data = open(path, "rb").read()
    if len(data) < 20:
        raise ValueError(f"{path}: too short for a GLB")
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != GLB_MAGIC or version != 2 or length > len(data):
        raise ValueError(f"{path}: not a glTF 2.0 GLB")
    doc, binary, off = None, b"", 12
    while off + 8 <= length:
        size, kind = struct.unpack_from("<II", data, off)
        chunk = data[off + 8: off + 8 + size]
        if kind == CHUNK_JSON:
            doc = json.loads(chunk.decode("utf-8"))
        elif kind == CHUNK_BIN:
            binary = chunk
        off += 8 + size
    if doc is None:
        raise ValueError(f"{path}: no JSON chunk")
    return doc, binary


def mesh_primitives(doc):
    """The triangle primitives of every mesh (assimp writes one mesh per 3ds object)."""
    prims = []
    for mesh in doc.get("meshes", []):
        for p in mesh.get("primitives", []):
            if p.get("mode", 4) != 4:
                raise ValueError("only triangle lists are converted")
            if "POSITION" not in p.get("attributes", {}):
                raise ValueError("a primitive without POSITION")
            prims.append(p)
    if not prims:
        raise ValueError("no mesh")
    return prims


def bounds(doc, prims):
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for p in prims:
        acc = doc["accessors"][p["attributes"]["POSITION"]]
        if "min" not in acc or "max" not in acc:
            raise ValueError("POSITION without min/max")
        lo = [min(a, b) for a, b in zip(lo, acc["min"])]
        hi = [max(a, b) for a, b in zip(hi, acc["max"])]
    return lo, hi


def triangle_count(doc, prims):
    n = 0
    for p in prims:
        if "indices" in p:
            n += doc["accessors"][p["indices"]]["count"] // 3
        else:
            n += doc["accessors"][p["attributes"]["POSITION"]]["count"] // 3
    return n


def quat_z_to(d):
    """Unit quaternion (x, y, z, w) turning +Z onto the unit vector d (d != -Z)."""
    x, y, z = -d[1], d[0], 0.0  # cross((0, 0, 1), d)
    w = 1.0 + d[2]
    n = math.sqrt(x * x + y * y + z * z + w * w)
    return [x / n, y / n, z / n, w / n]


def shading_scene(doc, model_name, bin_uri, shading):
    """glmark2's shading scene for one shading model, as a glTF document."""
    prims = mesh_primitives(doc)
    lo, hi = bounds(doc, prims)
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    diameter = math.dist(lo, hi)
    r = diameter / 2
    eye = [centre[0], centre[1], centre[2] + 2.0 + r]
    camera = {"type": "perspective",
              "perspective": {"yfov": 2.0 * math.atan(r / (2.0 + r)), "znear": 2.0, "zfar": 2.0 + diameter}}
    if shading == "gouraud":
        to_light = [c / math.sqrt(900.0) for c in (20.0, 20.0, 10.0)]
        light = {"type": "directional", "color": [1.0, 1.0, 1.0], "intensity": 1.0}
        light_node = {"name": "light", "rotation": quat_z_to(to_light),
                      "extensions": {"KHR_lights_punctual": {"light": 0}}}
        values = {"ambient": [0.0, 0.0, 0.0], "diffuse": [0.0, 0.0, 1.0]}
        technique, ambient = "LAMBERT", [0.0, 0.0, 0.0]
    elif shading == "phong":
        light = {"type": "point", "color": [1.0, 1.0, 1.0], "intensity": 0.8,
                 "extras": {"attenuation": [1.0, 0.0, 0.0]}}
        light_node = {"name": "light", "translation": [eye[0], eye[1] + 1.0, eye[2]],
                      "extensions": {"KHR_lights_punctual": {"light": 0}}}
        values = {"ambient": [0.2, 0.2, 0.2], "diffuse": [0.0, 0.0, 1.0],
                  "specular": [1.0, 1.0, 1.0], "shininess": 100.0}
        technique, ambient = "PHONG", [0.1, 0.1, 0.1]
    else:
        raise ValueError(f"shading {shading}: expected gouraud or phong")
    material = {"name": f"glmark2-{shading}",
                "pbrMetallicRoughness": {"baseColorFactor": [0.0, 0.0, 1.0, 1.0], "metallicFactor": 0.0},
                "extensions": {"KHR_materials_common": {"technique": technique, "values": values}},
                "extras": {"shading": shading}}
    # Positions and indices only: the loader recomputes the normals as glmark2 does.
    # Accessors are renumbered to those kept (NORMAL is dropped).
    accessors, renumber = [], {}

    def keep(index):
        if index not in renumber:
            renumber[index] = len(accessors)
            accessors.append(doc["accessors"][index])
        return renumber[index]

    out_prims = []
    for p in prims:
        q = {"mode": 4, "material": 0, "attributes": {"POSITION": keep(p["attributes"]["POSITION"])}}
        if "indices" in p:
            q["indices"] = keep(p["indices"])
        out_prims.append(q)
    buffer = dict(doc["buffers"][0])
    buffer["uri"] = bin_uri
    return {
        "asset": {"version": "2.0", "generator": f"vkphong tools/peer_bench.py (glmark2 shading scene, {model_name})"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_common"],
        "extensions": {"KHR_lights_punctual": {"lights": [light]}},
        "scene": 0,
        "scenes": [{"name": f"glmark2 shading {model_name} {shading}", "nodes": [0, 1, 2],
                    "extras": {"ambient": ambient}}],
        "nodes": [{"name": "camera", "camera": 0, "translation": eye}, light_node,
                  {"name": model_name, "mesh": 0}],
        "cameras": [camera],
        "meshes": [{"name": model_name, "primitives": out_prims}],
        "materials": [material],
        "accessors": accessors,
        "bufferViews": doc["bufferViews"],
        "buffers": [buffer],
    }


def write_scenes(glb, outdir, name):
    doc, binary = read_glb(glb)
    if len(doc.get("buffers", [])) != 1:
        raise ValueError(f"{glb}: expected one buffer")
    os.makedirs(outdir, exist_ok=True)
    with open(os.path.join(outdir, name + ".bin"), "wb") as f:
        f.write(binary)
    for shading in ("gouraud", "phong"):
        scene = shading_scene(doc, name, name + ".bin", shading)
        with open(os.path.join(outdir, f"{name}-{shading}.gltf"), "w") as f:
            json.dump(scene, f, indent=1)
    print(f"{name}: {triangle_count(doc, mesh_primitives(doc))} triangles")


# ---- result parsers -------------------------------------------------------------

# glmark2 and vkmark print one line per benchmark, e.g.
#   [shading] model=cat:shading=phong: FPS: 198 FrameTime: 5.051 ms
# glmark2 2023.01's FrameTime is its own mean frame time; vkmark prints 1000 / its
# integer FPS (so ~0.5/FPS relative resolution). A line that looks like a result but
# does not parse (e.g. vkmark's "inf" at 0 FPS) is an error, not a skipped line.
RESULT = re.compile(r"^\[(?P<scene>[\w-]+)\]\s+(?P<options>\S*?):?\s+FPS:\s*(?P<fps>\d+(?:\.\d+)?)"
                    r"\s+FrameTime:\s*(?P<ms>\d+(?:\.\d+)?)\s*ms\s*$")


RESULT_LIKE = re.compile(r"^\[[\w-]+\].*\bFPS:")


def parse_results(text):
    """[{scene, options: {k: v}, fps, frame_ms}] from glmark2's or vkmark's stdout."""
    out = []
    for line in text.splitlines():
        m = RESULT.match(line.strip())
        if not m:
            if RESULT_LIKE.match(line.strip()):
                raise ValueError(f"unreadable result line: {line!r}")
            continue
        opts = {}
        for kv in m.group("options").split(":"):
            if "=" in kv:
                k, v = kv.split("=", 1)
                opts[k] = v
        fps, ms = float(m.group("fps")), float(m.group("ms"))
        if fps <= 0 or not math.isfinite(ms):
            raise ValueError(f"bad result line: {line!r}")
        out.append({"scene": m.group("scene"), "options": opts, "fps": fps, "frame_ms": ms})
    return out


def parse_vkphong(doc):
    """[(scene file, shading, cpu median ms, gpu median ms, run)] from vkphong bench --json."""
    return [(os.path.basename(r["scene"]), r["shading"], r["cpu_ms"]["median"], r["gpu_ms"]["median"], r)
            for r in doc["runs"]]


# ---- report ------------------------------------------------------------------

def collect(results_dir):
    """{(model, shading): {"glmark2": [ms..], "vkmark": [..], "vk_cpu": [..], "vk_gpu": [..], "run": run}}"""
    table = {}
    for fname in sorted(os.listdir(results_dir)):
        path = os.path.join(results_dir, fname)
        if fname.startswith(("glmark2", "vkmark")) and fname.endswith(".txt"):
            peer = "glmark2" if fname.startswith("glmark2") else "vkmark"
            for r in parse_results(open(path).read()):
                key = (r["options"].get("model", "cat"), r["options"].get("shading", "gouraud"))
                table.setdefault(key, {}).setdefault(peer, []).append(r["frame_ms"])
        elif fname.startswith("vkphong") and fname.endswith(".json"):
            for scene, shading, cpu, gpu, run in parse_vkphong(json.load(open(path))):
                model = re.sub(r"-(gouraud|phong)\.gltf$", "", scene)
                # vkphong as built (its default order), or with the other order (peer-bench.sh's -file run)
                tag = "alt" if fname.endswith(("-file.json", "-vc.json")) else "asis"
                e = table.setdefault((model, shading), {})
                e.setdefault(f"vk_cpu_{tag}", []).append(cpu)
                e.setdefault(f"vk_gpu_{tag}", []).append(gpu)
                e[f"run_{tag}"] = run
    return table


def fmt(values):
    return f"{statistics.median(values):.2f}" if values else "-"


def report(results_dir):
    table = collect(results_dir)
    if not table:
        raise ValueError(f"{results_dir}: no results")
    lines = ["| model (triangles) | shading | glmark2 ms | vkmark ms | vkphong submit->fence ms "
             "| vkphong GPU draw ms | vkphong file order ms | ratio vkphong/faster peer | target 0.8 |",
             "|---|---|---|---|---|---|---|---|---|"]
    order = {"cat": 0, "asteroid-high": 1, "bunny": 2}
    for (model, shading) in sorted(table, key=lambda k: (order.get(k[0], 9), k[0], k[1])):
        e = table[(model, shading)]
        run = e.get("run_asis") or e.get("run_alt") or {}
        peers = [statistics.median(e[p]) for p in ("glmark2", "vkmark") if e.get(p)]
        vk = e.get("vk_cpu_asis", [])
        best = min([statistics.median(v) for v in (vk, e.get("vk_cpu_alt", [])) if v], default=None)
        ratio = best / min(peers) if peers and best is not None else None
        tris = f"{run['triangles']:,}" if isinstance(run.get("triangles"), int) else "?"
        verdict = "-" if ratio is None else ("met" if ratio <= 0.8 else "not met")
        lines.append(f"| {model} ({tris}) | {shading} | {fmt(e.get('glmark2', []))} | {fmt(e.get('vkmark', []))} "
                     f"| {fmt(vk)} | {fmt(e.get('vk_gpu_asis', []))} | {fmt(e.get('vk_cpu_alt', []))} "
                     f"| {'-' if ratio is None else f'{ratio:.2f}'} | {verdict} |")
    lines.append("")
    lines.append("Medians over rounds. Ratio: vkphong's better submit->fence median (as built: the "
                 "vertex-cache order, or the file's) / the faster peer's frame time.")
    lines.append("")
    lines.append("| model | shading | vs_invocations | 3 x triangles | fs_invocations | covered pixels |")
    lines.append("|---|---|---|---|---|---|")
    for (model, shading) in sorted(table, key=lambda k: (order.get(k[0], 9), k[0], k[1])):
        for tag in ("asis", "alt"):
            run = table[(model, shading)].get(f"run_{tag}")
            if run:
                order_note = " (vertex cache)" if run.get("vertex_cache_optimised") else " (file order)"
                lines.append(f"| {model}{order_note} | {shading} "
                             f"| {run['vs_invocations']:,} | {3 * run['triangles']:,} "
                             f"| {run['fs_invocations']:,} | {run['covered_pixels']:,} |")
    lines += increment_table(table, order)
    return "\n".join(lines) + "\n"


# The issue-15 targets of the whole frame (vkphong / glmark2, same round).
FRAME_TARGETS = {"gouraud": 1.3, "phong": 1.5}


def per_round(a, b):
    """Medians and ranges of a[i] / b[i] over the rounds both have."""
    n = min(len(a), len(b))
    return [a[i] / b[i] for i in range(n) if b[i] > 0]


def increment_table(table, order):
    """Per round: each shading's ratio to glmark2, and Phong's per-fragment
    increment over Gouraud ((Phong - Gouraud) / fs_invocations at one light),
    vkphong's against glmark2's. glmark2's fragment count is taken as
    vkphong's (both shade whole 4x4 blocks; measured equal within 8 % on the
    spinning cat, docs/peers.md)."""
    lines = ["", "Per round (same round, vkphong as built, submit->fence / glmark2 FrameTime):", "",
             "| model | shading | ratio median (min-max) | target | Phong - Gouraud, ns per fragment: vkphong / glmark2 "
             "| increment ratio (target 1.5) |",
             "|---|---|---|---|---|---|"]
    for model in sorted({k[0] for k in table}, key=lambda m: (order.get(m, 9), m)):
        g, p = table.get((model, "gouraud"), {}), table.get((model, "phong"), {})
        for shading, e in (("gouraud", g), ("phong", p)):
            r = per_round(e.get("vk_cpu_asis", []), e.get("glmark2", []))
            if not r:
                continue
            target = FRAME_TARGETS[shading]
            cell = f"{statistics.median(r):.2f} ({min(r):.2f}-{max(r):.2f})"
            verdict = f"<= {target}: {'met' if statistics.median(r) <= target else 'not met'}"
            inc = "-"
            inc_ratio = "-"
            run = p.get("run_asis") or {}
            fs = run.get("fs_invocations")
            if shading == "phong" and fs:
                vk_inc = per_round_diff(p.get("vk_cpu_asis", []), g.get("vk_cpu_asis", []))
                gl_inc = per_round_diff(p.get("glmark2", []), g.get("glmark2", []))
                if vk_inc and gl_inc:
                    vk_ns, gl_ns = statistics.median(vk_inc) * 1e6 / fs, statistics.median(gl_inc) * 1e6 / fs
                    inc = f"{vk_ns:.2f} / {gl_ns:.2f} (fs {fs:,})"
                    if gl_ns > 0:
                        inc_ratio = f"{vk_ns / gl_ns:.2f} ({'met' if vk_ns / gl_ns <= 1.5 else 'not met'})"
            lines.append(f"| {model} | {shading} | {cell} | {verdict} | {inc} | {inc_ratio} |")
    return lines


def per_round_diff(a, b):
    n = min(len(a), len(b))
    return [a[i] - b[i] for i in range(n)]


def main(argv):
    try:
        if len(argv) == 5 and argv[1] == "scene":
            write_scenes(argv[2], argv[3], argv[4])
        elif len(argv) == 3 and argv[1] == "report":
            sys.stdout.write(report(argv[2]))
        else:
            sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
            return 2
    except (OSError, ValueError, KeyError) as e:
        sys.stderr.write(f"peer_bench: error: {e}\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
