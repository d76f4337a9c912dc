#!/usr/bin/python3
"""The measurements of docs/shading-hybrid.md (and the hybrid/reduced-normals rows of
docs/shading-reduced-normals.md): scenes, tables and the per-pixel checks.

usage: tools/hybrid_tables.py COMMAND ARGS...
  variants DIR            from DIR/default.gltf (tools/gen_scenes.py DIR) write the n = 2 and
                          n = 4096 variants and their 16-light versions (default-n2.gltf,
                          default-n4096.gltf, default-n2-l16.gltf, default-n4096-l16.gltf)
  medians OUT.json A.r1.json A.r2.json ...
                          one run per scene/size/lights/model: GPU median = median over the
                          files of each file's median, min/max their range
  table MODELS FILES...   the doc's table rows: per-model median of medians, per-invocation
                          ratios (median [range]), counts; then the error rows
  sphere-gltf T L OUT.gltf
                          the bench's sphere:T with --lights L as a glTF file (same vertices,
                          normals, indices, material, ambient, lights and camera)
  aov-check H.exr P.exr G.exr
                          hybrid, Phong and Gouraud renders with --aov: where hybrid's specular
                          equals Phong's or Gouraud's, and the 2^-12 bound
  flagged                 highlight_bound.glsl transcribed to numpy on the bench's sphere:
                          the flagged-triangle counts per tessellation and light count
Needs python3-numpy (tools/setup.sh test). Reads vkphong's EXR files itself (scanline,
ZIP/ZIPS or none, FLOAT/HALF), so it needs no OpenEXR binding.
"""
import base64
import json
import math
import os
import statistics as st
import struct
import sys
import zlib

import numpy as np


# ---------------------------------------------------------------- EXR reading
def read_exr(path):
    b = open(path, 'rb').read()
    assert struct.unpack_from('<I', b, 0)[0] == 20000630
    p = 8; attrs = {}
    while b[p] != 0:
        e = b.index(b'\0', p); name = b[p:e].decode(); p = e + 1
        e = b.index(b'\0', p); typ = b[p:e].decode(); p = e + 1
        size = struct.unpack_from('<i', b, p)[0]; p += 4
        attrs[name] = (typ, b[p:p + size]); p += size
    p += 1
    ch = []; raw = attrs['channels'][1]; q = 0
    while raw[q] != 0:
        e = raw.index(b'\0', q); n = raw[q:e].decode(); q = e + 1
        pt = struct.unpack_from('<i', raw, q)[0]; q += 16
        ch.append((n, pt))
    xmin, ymin, xmax, ymax = struct.unpack('<4i', attrs['dataWindow'][1])
    w, h = xmax - xmin + 1, ymax - ymin + 1
    comp = attrs['compression'][1][0]
    lpb = {0: 1, 1: 1, 2: 1, 3: 16}[comp]
    offs = struct.unpack_from('<%dQ' % ((h + lpb - 1) // lpb), b, p)
    out = {n: np.zeros((h, w), np.float32) for n, _ in ch}
    for o in offs:
        y, size = struct.unpack_from('<ii', b, o)
        data = b[o + 8:o + 8 + size]
        lines = min(lpb, ymax + 1 - y)
        expect = sum(w * (4 if pt == 2 else 2) for _, pt in ch) * lines
        if comp in (2, 3) and size < expect:
            t = np.frombuffer(zlib.decompress(data), np.uint8).astype(np.int32)
            t = (np.cumsum(np.concatenate([t[:1], t[1:] - 128])) & 0xFF).astype(np.uint8)
            half = (len(t) + 1) // 2
            d = np.empty_like(t); d[0::2] = t[:half]; d[1::2] = t[half:]
            data = d.tobytes()
        q = 0
        for l in range(lines):
            for n, pt in ch:
                nb = w * (4 if pt == 2 else 2)
                out[n][y - ymin + l] = np.frombuffer(data[q:q + nb], '<f4' if pt == 2 else '<f2')
                q += nb
    return out


# ------------------------------------------- the highlight bound, in numpy
T_HR = 1.0 / 4096; SLACK = 1e-4; HALF_PI = math.pi / 2; NOCONE = 4.0

def sphere(t):
    t = max(t, 20)
    stacks = max(2, round(0.5 + math.sqrt(0.25 + t / 4.0)))
    slices = max(3, round(t / (2.0 * (stacks - 1))))
    P = [(0, 1, 0)]
    for r in range(1, stacks):
        th = math.pi * r / stacks
        for s in range(slices):
            ph = 2 * math.pi * s / slices
            P.append((math.sin(th) * math.sin(ph), math.cos(th), math.sin(th) * math.cos(ph)))
    south = len(P); P.append((0, -1, 0))
    rv = lambda r, s: 1 + (r - 1) * slices + (s % slices)
    I = []
    for s in range(slices):
        I.append((0, rv(1, s), rv(1, s + 1))); I.append((south, rv(stacks - 1, s + 1), rv(stacks - 1, s)))
    for r in range(1, stacks - 1):
        for s in range(slices):
            a, b, c, d = rv(r, s), rv(r, s + 1), rv(r + 1, s), rv(r + 1, s + 1)
            I.append((a, c, d)); I.append((a, d, b))
    return np.array(P, float), np.array(I, int)

def nrm(v): return v / np.linalg.norm(v, axis=-1, keepdims=True)
def ang(a, b): return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, -1))

def cone(a, b, c):
    a, b, c = nrm(a), nrm(b), nrm(c); s = a + b + c; ln = np.linalg.norm(s, axis=-1)
    ax = s / ln[:, None]
    an = np.maximum(ang(ax, a), np.maximum(ang(ax, b), ang(ax, c))) + SLACK
    return ax, np.where((ln > 1e-6) & (an < HALF_PI), an, NOCONE)

def flagged(P, I, lights, eye, ks=0.5, n=40.0):
    A, B, C = P[I[:, 0]], P[I[:, 1]], P[I[:, 2]]
    Nax, Nan = cone(A, B, C)  # vertex normals = positions on the unit sphere
    Vax, Van = cone(eye - A, eye - B, eye - C)
    cen = (A + B + C) / 3; r = np.max([np.linalg.norm(X - cen, axis=1) for X in (A, B, C)], axis=0)
    total = np.zeros(len(I))
    for lp, li in lights:
        dmin = np.maximum(np.linalg.norm(lp - cen, axis=1) - r, 0.0)
        att = 1.0 / np.maximum(dmin * dmin, 1e-12)
        Lax, Lan = cone(lp - A, lp - B, lp - C)
        R0 = 2 * np.sum(Nax * Lax, -1)[:, None] * Nax - Lax
        gap = ang(R0, Vax) - 2 * Nan - Lan - Van
        c = np.where(gap > 0, np.cos(gap), 1.0)
        f = np.where(c > 0, np.power(np.maximum(c, 1e-300), n), 0.0)
        f = np.where(ang(Nax, Lax) - Nan - Lan >= HALF_PI, 0.0, f)
        f = np.where((Nan >= HALF_PI) | (Lan >= HALF_PI) | (Van >= HALF_PI), 1.0, f)
        total += att * li * ks * f
    return ~(total <= T_HR)

def cmd_flagged(args):
    eye = np.array([0, 0, 4.0])
    for L in (4, 16, 64):
        ring = [(np.array([2.5 * math.cos(2 * math.pi * (i + .25) / L), 2.5 * math.sin(2 * math.pi * (i + .25) / L), 3.0]), 16.0 / L) for i in range(L)]
        for t in (2000, 20000, 200000, 2000000):
            if L > 4 and t != 20000: continue
            P, I = sphere(t); f = flagged(P, I, ring, eye)
            A, B, C = P[I[:, 0]], P[I[:, 1]], P[I[:, 2]]
            fn = np.cross(B - A, C - A); cen = (A + B + C) / 3
            front = np.sum(fn * (eye - cen), -1) > 0
            area = np.abs(np.sum(fn * nrm(eye - cen), -1)) / np.sum((eye - cen) ** 2, -1)  # solid angle
            print(f"sphere:{t} lights {L}: {len(I)} triangles, flagged {f.sum()} ({f.mean():.3f}); front-facing {front.sum()}, "
                  f"flagged among them {np.mean(f[front]):.3f}; flagged share of the visible area {np.sum(area[front & f]) / np.sum(area[front]):.3f}")


# ------------------------------------------------------- scenes and tables
def cmd_variants(args):
    d0 = json.load(open(os.path.join(args[0], 'default.gltf')))
    for n in (2, 4096):
        d = json.loads(json.dumps(d0))
        for m in d['materials']: m['extensions']['KHR_materials_common']['values']['shininess'] = n
        json.dump(d, open(os.path.join(args[0], f'default-n{n}.gltf'), 'w'))
        d['extensions']['KHR_lights_punctual']['lights'][0]['intensity'] /= 16
        node = [x for x in d['nodes'] if 'extensions' in x][0]
        d['nodes'] += [json.loads(json.dumps(node)) for _ in range(15)]
        d['scenes'][d.get('scene', 0)]['nodes'] += list(range(len(d['nodes']) - 15, len(d['nodes'])))
        json.dump(d, open(os.path.join(args[0], f'default-n{n}-l16.gltf'), 'w'))


def cmd_sphere_gltf(args):
    t, L, out = int(args[0]), int(args[1]), args[2]
    P, I = sphere(t)
    pos = P.astype('<f4').tobytes(); idx = I.astype('<u4').tobytes(); buf = pos + pos + idx
    g = {"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_common"],
         "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                         {"buffer": 0, "byteOffset": len(pos), "byteLength": len(pos), "target": 34962},
                         {"buffer": 0, "byteOffset": 2 * len(pos), "byteLength": len(idx), "target": 34963}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(P), "type": "VEC3",
                        "min": [float(x) for x in P.min(0).astype('f4')], "max": [float(x) for x in P.max(0).astype('f4')]},
                       {"bufferView": 1, "componentType": 5126, "count": len(P), "type": "VEC3"},
                       {"bufferView": 2, "componentType": 5125, "count": I.size, "type": "SCALAR"}],
         "materials": [{"extensions": {"KHR_materials_common": {"technique": "PHONG", "values": {
             "ambient": [0.2, 0.2, 0.25, 1], "diffuse": [0.7, 0.5, 0.3, 1], "specular": [0.5, 0.5, 0.5, 1], "shininess": 40}}}}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
         "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "aspectRatio": 16 / 9}}],
         "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 16.0 / L}]}},
         "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 4.0]}] +
                  [{"translation": [2.5 * math.cos(2 * math.pi * (i + .25) / L), 2.5 * math.sin(2 * math.pi * (i + .25) / L), 3.0],
                    "extensions": {"KHR_lights_punctual": {"light": 0}}} for i in range(L)],
         "scenes": [{"nodes": list(range(2 + L)), "extras": {"ambient": [0.1, 0.1, 0.1]}}], "scene": 0}
    json.dump(g, open(out, 'w'))


def cmd_medians(args):
    groups = {}
    for f in args[1:]:
        for r in json.load(open(f))["runs"]:
            groups.setdefault((r["scene"], r["width"], r["height"], r["lights"], r["shading"]), []).append(r)
    runs = []
    for rs in groups.values():
        r = dict(rs[0]); meds = [x["gpu_ms"]["median"] for x in rs]
        r["gpu_ms"] = {"median": st.median(meds), "min": min(meds), "max": max(meds)}
        r["gpu_ms_frames"] = meds; r.pop("cpu_ms_frames", None); r["repeats"] = len(rs)
        runs.append(r)
    json.dump({"note": "medians over repeated bench invocations; gpu_ms.min/max: range of the per-invocation medians",
               "sources": args[1:], "runs": runs}, open(args[0], "w"), indent=1)


def cmd_table(args):
    models = args[0].split(","); files = args[1:]
    table = {}
    for f in files:
        for r in json.load(open(f))["runs"]:
            table.setdefault((r["scene"].split("/")[-1], r["width"], r["height"], r["lights"], r["shading"]), []).append(r)
    groups = []
    for k in table:
        if k[:4] not in groups: groups.append(k[:4])
    def rat(g, a, b):
        v = [x["gpu_ms"]["median"] / y["gpu_ms"]["median"] for x, y in zip(table[g + (a,)], table[g + (b,)])]
        return f"{st.median(v):.2f} [{min(v):.2f}–{max(v):.2f}]"
    for g in groups:
        cells = [g[0], f"{g[1]}x{g[2]}", str(g[3])]
        for m in models:
            cells.append(f"{st.median(x['gpu_ms']['median'] for x in table[g + (m,)]):.1f}")
        for a, b in [("hybrid", "phong"), ("hybrid", "gouraud"), ("reduced-normals", "phong")]:
            if a in models and b in models: cells.append(rat(g, a, b))
        r0 = table[g + (models[0],)][0]
        cells += [f"{r0['triangles']:,}", f"{r0['vs_invocations']:,}", "/".join(f"{table[g + (m,)][0]['fs_invocations']:,}" for m in models)]
        print("| " + " | ".join(cells + [str(len(table[g + (models[0],)]))]) + " |")
    for g in groups:
        for m in models:
            es = {e["reference"]: e for e in table[g + (m,)][0]["errors"]}
            c = [g[0], f"{g[1]}x{g[2]}", str(g[3]), m]
            for ref in ("phong-fp64-mesh", "exact-sphere"):
                e = es.get(ref)
                c += [f"{e['p99_rel']:.3g}", f"{e['max_rel']:.3g}", f"{e['rmse']:.3g}"] if e else ["–"] * 3
            print("| " + " | ".join(c) + " |")


# -------------------------------------------------- per-pixel AOV check
def cmd_aov_check(args):
    h, p, g = (read_exr(f) for f in args[:3])
    c0 = h['A'] > 0.5
    cov = c0.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            cov &= np.roll(np.roll(c0, dy, 0), dx, 1)
    T = 1 / 4096
    spec = lambda im: np.stack([im['specular.' + c] for c in 'RGB'], -1)[cov].astype(float)
    sh, sp, sg = spec(h), spec(p), spec(g)
    d = lambda a, b: np.max(np.abs(a - b), -1)
    tol = lambda b: 1e-4 * np.max(b, -1) + 1e-9
    isP, isG = d(sh, sp) <= tol(sp), d(sh, sg) <= tol(sg)
    above = np.any(sp > T, -1)
    print(f"interior pixels {cov.sum()} (of {c0.sum()} covered)")
    print(f"specular within 1e-4 rel + 1e-9 of: Phong only {np.mean(isP & ~isG):.3f}, Gouraud only {np.mean(isG & ~isP):.3f}, both {np.mean(isP & isG):.3f}, neither {np.mean(~isP & ~isG):.5f}")
    print(f"Phong specular > 2^-12 at {above.mean():.3f} of them; there hybrid = Phong (1e-4 rel) at {np.mean(isP[above]):.6f}, max rel diff {np.max(d(sh, sp)[above] / np.max(sp[above], -1)) if above.any() else 0:.3g}")
    print(f"max |hybrid - Phong| specular, all interior pixels: {d(sh, sp).max():.3g} (bound 2^-12 = {T:.3g}); where Phong <= 2^-12: {d(sh, sp)[~above].max():.3g}")
    worst = 0; worst_abs = 0
    for l in ('emission', 'ambient', 'diffuse', 'transmitted'):
        a = np.stack([h[l + '.' + c] for c in 'RGB'], -1)[cov].astype(float); b = np.stack([g[l + '.' + c] for c in 'RGB'], -1)[cov].astype(float)
        worst = max(worst, np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-6))); worst_abs = max(worst_abs, np.max(np.abs(a - b)))
    print(f"max rel |hybrid - Gouraud| of emission, ambient, diffuse, transmitted: {worst:.3g} (max abs {worst_abs:.3g})")


COMMANDS = {"variants": (cmd_variants, 1), "medians": (cmd_medians, 2), "table": (cmd_table, 2),
            "sphere-gltf": (cmd_sphere_gltf, 3), "aov-check": (cmd_aov_check, 3),
            "flagged": (cmd_flagged, 0)}


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in COMMANDS or sys.argv[1] in ("-h", "--help"):
        sys.exit(__doc__)
    fn, least = COMMANDS[sys.argv[1]]
    if len(sys.argv) - 2 < least:
        sys.exit(__doc__)
    fn(sys.argv[2:])


if __name__ == "__main__":
    main()
