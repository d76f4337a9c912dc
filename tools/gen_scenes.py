#!/usr/bin/env python3
"""Generate vkphong's shipped glTF 2.0 test scenes.

Usage: python3 tools/gen_scenes.py [OUTDIR]   (default: scenes/ next to tools/)

Python 3 standard library only, deterministic: the same bytes on every run.
Every file is self-contained (one buffer as a base64 data: URI) and follows the
conventions in docs/scene-format.md (KHR_materials_common PHONG materials,
KHR_lights_punctual lights with extras.attenuation, scene extras.ambient).

Scenes written:
  default.gltf          the lecture's 15 spheres: rows ks = 0.3, 0.5, 0.7 (top to
                        bottom), columns n = 2, 20, 50, 100, 200 (left to right).
  shading_compare.gltf  one coarse sphere three times: extras.shading flat,
                        gouraud, phong (left to right).
"""

import base64
import json
import math
import os
import struct
import sys

GENERATOR = "vkphong gen_scenes.py"
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UNSIGNED_SHORT = 5123
UNSIGNED_INT = 5125


def f32(x):
    """Round a Python float to the nearest float32 (as a Python float)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def rnd(x, digits=6):
    """Fixed-precision float for JSON (avoids 0.30000000000000004 and -0.0)."""
    v = round(float(x), digits)
    return 0.0 if v == 0.0 else v


# ---------------------------------------------------------------------------
# Geometry


def uv_sphere(segments, rings, radius=1.0):
    """A UV sphere centred on the origin, poles on +Y and -Y.

    Vertices: one at each pole, plus `rings - 1` latitude rings of
    `segments + 1` vertices each (the seam vertex is duplicated so a ring's
    first and last vertex share a position). Normals are position / radius.
    Triangles are counter-clockwise seen from outside; the polar caps are
    fans around the single pole vertex, so no triangle is degenerate.

    Returns (positions, normals, indices) as lists of floats (float32-rounded
    xyz triples flattened) and ints.
    """
    if segments < 3 or rings < 2:
        raise ValueError("uv_sphere needs segments >= 3 and rings >= 2")
    positions = []
    normals = []

    def add(nx, ny, nz):
        # Clean tiny values such as cos(pi/2) = 6e-17 to an exact zero.
        n = [0.0 if abs(c) < 1e-15 else c for c in (nx, ny, nz)]
        normals.extend(f32(c) for c in n)
        positions.extend(f32(c * radius) for c in n)

    add(0.0, 1.0, 0.0)  # vertex 0: north pole
    for i in range(1, rings):
        theta = math.pi * i / rings  # polar angle from +Y
        st, ct = math.sin(theta), math.cos(theta)
        for j in range(segments + 1):
            # phi = 0 on +Z, increasing towards +X; the seam (j = segments)
            # repeats j = 0 exactly.
            phi = 2.0 * math.pi * (j % segments) / segments
            add(st * math.sin(phi), ct, st * math.cos(phi))
    south = len(positions) // 3
    add(0.0, -1.0, 0.0)

    def ring(i, j):  # i in 1..rings-1, j in 0..segments
        return 1 + (i - 1) * (segments + 1) + j

    indices = []
    for j in range(segments):  # north cap
        indices += [0, ring(1, j), ring(1, j + 1)]
    for i in range(1, rings - 1):
        for j in range(segments):
            a, b = ring(i, j), ring(i + 1, j)
            c, d = ring(i + 1, j + 1), ring(i, j + 1)
            indices += [a, b, c, a, c, d]
    for j in range(segments):  # south cap
        indices += [ring(rings - 1, j), south, ring(rings - 1, j + 1)]

    _check_sphere(positions, indices)
    return positions, normals, indices


def _check_sphere(positions, indices):
    """Every triangle has positive area and faces outwards (CCW from outside)."""
    for t in range(0, len(indices), 3):
        p = [positions[3 * k:3 * k + 3] for k in indices[t:t + 3]]
        e1 = [p[1][k] - p[0][k] for k in range(3)]
        e2 = [p[2][k] - p[0][k] for k in range(3)]
        n = (e1[1] * e2[2] - e1[2] * e2[1],
             e1[2] * e2[0] - e1[0] * e2[2],
             e1[0] * e2[1] - e1[1] * e2[0])
        centroid = [sum(q[k] for q in p) for k in range(3)]
        if sum(n[k] * centroid[k] for k in range(3)) <= 0.0:
            raise AssertionError("sphere triangle %d is degenerate or inward" % (t // 3))


# ---------------------------------------------------------------------------
# glTF assembly


class Gltf:
    def __init__(self):
        self.bin = bytearray()
        self.buffer_views = []
        self.accessors = []

    def _view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin),
                "byteLength": len(data), "target": target}
        self.bin += data
        self.buffer_views.append(view)
        return len(self.buffer_views) - 1

    def vec3(self, values, with_bounds):
        data = struct.pack("<%df" % len(values), *values)
        acc = {"bufferView": self._view(data, ARRAY_BUFFER), "byteOffset": 0,
               "componentType": FLOAT, "count": len(values) // 3, "type": "VEC3"}
        if with_bounds:
            cols = [values[k::3] for k in range(3)]
            acc["min"] = [min(c) for c in cols]
            acc["max"] = [max(c) for c in cols]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def indices(self, values, vertex_count):
        if vertex_count < 65536:
            fmt, ctype = "<%dH", UNSIGNED_SHORT
        else:
            fmt, ctype = "<%dI", UNSIGNED_INT
        data = struct.pack(fmt % len(values), *values)
        acc = {"bufferView": self._view(data, ELEMENT_ARRAY_BUFFER), "byteOffset": 0,
               "componentType": ctype, "count": len(values), "type": "SCALAR",
               "min": [min(values)], "max": [max(values)]}
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def sphere(self, segments, rings):
        """Adds one sphere's accessors; returns the primitive attributes."""
        pos, nrm, idx = uv_sphere(segments, rings)
        vcount = len(pos) // 3
        return {"attributes": {"POSITION": self.vec3(pos, True),
                               "NORMAL": self.vec3(nrm, False)},
                "indices": self.indices(idx, vcount),
                "vcount": vcount, "tcount": len(idx) // 3}

    def buffer(self):
        while len(self.bin) % 4:
            self.bin.append(0)
        uri = "data:application/octet-stream;base64," + \
            base64.b64encode(bytes(self.bin)).decode("ascii")
        return {"byteLength": len(self.bin), "uri": uri}


def phong_material(name, ambient, diffuse, specular, shininess, extras=None):
    """KHR_materials_common PHONG with a pbrMetallicRoughness fallback.

    Fallback: baseColor = diffuse, metallic 0, and the roughness that the
    documented Blinn mapping n = 2/alpha^2 - 2, alpha = roughness^2, sends back
    to this shininess.
    """
    alpha = math.sqrt(2.0 / (shininess + 2.0))
    mat = {
        "name": name,
        "pbrMetallicRoughness": {
            "baseColorFactor": [rnd(c) for c in diffuse],
            "metallicFactor": 0.0,
            "roughnessFactor": rnd(math.sqrt(alpha), 4),
        },
        "extensions": {"KHR_materials_common": {
            "technique": "PHONG",
            "values": {
                "ambient": [rnd(c) for c in ambient],
                "diffuse": [rnd(c) for c in diffuse],
                "specular": [rnd(c) for c in specular],
                "shininess": shininess,
            },
        }},
    }
    if extras:
        mat["extras"] = extras
    return mat


def frame_tan(centres, radius, eye_z):
    """Largest tan of the angle off the view axis (x and y separately) at
    which a camera at (0, 0, eye_z) looking down -Z sees a sphere of `radius`
    around any of `centres`: the tangent planes x = t (eye_z - z)."""
    def t(c, cz):
        L = eye_z - cz
        c = abs(c)
        return (c * L + radius * math.sqrt(c * c + L * L - radius * radius)) / \
            (L * L - radius * radius)
    tx = max(t(c[0], c[2]) for c in centres)
    ty = max(t(c[1], c[2]) for c in centres)
    return tx, ty


def yfov_for(centres, radius, eye_z, aspect, margin):
    tx, ty = frame_tan(centres, radius, eye_z)
    half = max(ty, tx / aspect) * margin
    # Round up to 4 decimals so the margin is never lost to rounding.
    return math.ceil(2.0 * math.atan(half) * 1e4) / 1e4


def document(g, materials, meshes, nodes, lights, scene_name, ambient, comment):
    return {
        "asset": {"version": "2.0", "generator": GENERATOR,
                  "extras": {"description": comment}},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_common"],
        "extensions": {"KHR_lights_punctual": {"lights": lights}},
        "scene": 0,
        "scenes": [{"name": scene_name, "nodes": list(range(len(nodes))),
                    "extras": {"ambient": [rnd(c) for c in ambient]}}],
        "nodes": nodes,
        "cameras": [n.pop("_camera") for n in nodes if "_camera" in n],
        "meshes": meshes,
        "materials": materials,
        "accessors": g.accessors,
        "bufferViews": g.buffer_views,
        "buffers": [g.buffer()],
    }


def point_light(name):
    return {"name": name, "type": "point", "color": [1.0, 1.0, 1.0],
            "intensity": 1.0, "extras": {"attenuation": [1.0, 0.0, 0.0]}}


def camera_node(name, eye, yfov, aspect):
    return {"name": name, "translation": [rnd(c) for c in eye], "camera": 0,
            "_camera": {"name": name, "type": "perspective",
                        "perspective": {"aspectRatio": aspect, "yfov": yfov,
                                        "znear": 0.1}}}


def light_node(name, pos):
    return {"name": name, "translation": [rnd(c) for c in pos],
            "extensions": {"KHR_lights_punctual": {"light": 0}}}


def default_scene():
    g = Gltf()
    sph = g.sphere(64, 32)
    ks_rows = [0.3, 0.5, 0.7]
    n_cols = [2, 20, 50, 100, 200]
    spacing = 2.5
    ka, kd = 0.1, 0.45
    eye_z, aspect = 16.0, 1.3333333

    cam_light = []
    materials, meshes, sphere_nodes, centres = [], [], [], []
    for r, ks in enumerate(ks_rows):
        for c, n in enumerate(n_cols):
            name = "ks%s_n%d" % (rnd(ks), n)
            x = (c - (len(n_cols) - 1) / 2.0) * spacing
            y = ((len(ks_rows) - 1) / 2.0 - r) * spacing  # row 0 on top (+Y)
            centres.append((x, y, 0.0))
            materials.append(phong_material(name, [ka, ka, ka, 1.0], [kd, kd, kd, 1.0],
                                            [ks, ks, ks, 1.0], n))
            meshes.append({"name": "sphere_" + name, "primitives": [{
                "attributes": dict(sph["attributes"]), "indices": sph["indices"],
                "material": len(materials) - 1, "mode": 4}]})
            sphere_nodes.append({"name": "sphere_r%d_c%d_%s" % (r, c, name),
                                 "mesh": len(meshes) - 1,
                                 "translation": [rnd(x), rnd(y), 0.0]})
    yfov = yfov_for(centres, 1.0, eye_z, aspect, 1.1)
    cam_light.append(camera_node("camera", (0.0, 0.0, eye_z), yfov, aspect))
    cam_light.append(light_node("point_light", (-6.0, 6.0, 10.0)))
    doc = document(g, materials, meshes, cam_light + sphere_nodes,
                   [point_light("point_light")], "default", [1.0, 1.0, 1.0],
                   "15 spheres: rows ks = 0.3, 0.5, 0.7 (top to bottom), columns "
                   "n = 2, 20, 50, 100, 200 (left to right); ka = 0.1, kd = 0.45, "
                   "Ia = 1, one point light Il = 1 without attenuation.")
    info = {"vertices": sph["vcount"], "triangles": sph["tcount"],
            "instances": len(meshes), "yfov": yfov,
            "camera": (0.0, 0.0, eye_z), "light": (-6.0, 6.0, 10.0)}
    return doc, info


def shading_compare_scene():
    g = Gltf()
    sph = g.sphere(16, 8)
    spacing = 2.5
    eye_z, aspect = 9.0, 2.0
    light = (-4.0, 4.0, 8.0)
    cam_light = []
    materials, meshes, sphere_nodes, centres = [], [], [], []
    shadings = ["flat", "gouraud", "phong"]
    for k, shading in enumerate(shadings):
        x = (k - (len(shadings) - 1) / 2.0) * spacing
        centres.append((x, 0.0, 0.0))
        materials.append(phong_material(shading, [0.1, 0.1, 0.1, 1.0],
                                        [0.6, 0.6, 0.6, 1.0], [0.5, 0.5, 0.5, 1.0],
                                        50, extras={"shading": shading}))
        meshes.append({"name": "sphere_" + shading, "primitives": [{
            "attributes": dict(sph["attributes"]), "indices": sph["indices"],
            "material": k, "mode": 4}]})
        sphere_nodes.append({"name": "sphere_" + shading, "mesh": k,
                             "translation": [rnd(x), 0.0, 0.0]})
    yfov = yfov_for(centres, 1.0, eye_z, aspect, 1.1)
    cam_light.append(camera_node("camera", (0.0, 0.0, eye_z), yfov, aspect))
    cam_light.append(light_node("point_light", light))
    doc = document(g, materials, meshes, cam_light + sphere_nodes,
                   [point_light("point_light")], "shading_compare", [1.0, 1.0, 1.0],
                   "One 16x8 UV sphere three times, materials identical except "
                   "extras.shading: flat, gouraud, phong (left to right).")
    info = {"vertices": sph["vcount"], "triangles": sph["tcount"],
            "instances": len(meshes), "yfov": yfov,
            "camera": (0.0, 0.0, eye_z), "light": light}
    return doc, info


def sphere_grid(g, sph, cols, rows, spacing, make_material):
    """rows x cols spheres in the XY plane, row 0 on top; one material each."""
    materials, meshes, nodes, centres = [], [], [], []
    for r in range(rows):
        for c in range(cols):
            x = (c - (cols - 1) / 2.0) * spacing
            y = ((rows - 1) / 2.0 - r) * spacing
            centres.append((x, y, 0.0))
            materials.append(make_material(r, c))
            meshes.append({"name": "sphere_r%d_c%d" % (r, c), "primitives": [{
                "attributes": dict(sph["attributes"]), "indices": sph["indices"],
                "material": len(materials) - 1, "mode": 4}]})
            nodes.append({"name": "sphere_r%d_c%d" % (r, c), "mesh": len(meshes) - 1,
                          "translation": [rnd(x), rnd(y), 0.0]})
    return materials, meshes, nodes, centres


def lambert_scene():
    """The default scene's 15 spheres, LAMBERT only, one directional light:
    the cheapest lighting there is, for measuring what specialisation saves."""
    g = Gltf()
    sph = g.sphere(64, 32)
    eye_z, aspect = 16.0, 1.3333333

    def material(r, c):
        m = phong_material("lambert_r%d_c%d" % (r, c), [0.1, 0.1, 0.1, 1.0],
                           [0.45, 0.45, 0.45, 1.0], [0.0, 0.0, 0.0, 1.0], 1)
        m["extensions"]["KHR_materials_common"]["technique"] = "LAMBERT"
        return m
    materials, meshes, nodes, centres = sphere_grid(g, sph, 5, 3, 2.5, material)
    yfov = yfov_for(centres, 1.0, eye_z, aspect, 1.1)
    sun = {"name": "sun", "type": "directional", "color": [1.0, 1.0, 1.0], "intensity": 1.0}
    sun_node = {"name": "sun", "rotation": [-0.2126311, -0.2126311, 0.0, 0.9537169],
                "extensions": {"KHR_lights_punctual": {"light": 0}}}
    doc = document(g, materials, meshes, [camera_node("camera", (0.0, 0.0, eye_z), yfov, aspect), sun_node] + nodes,
                   [sun], "lambert", [1.0, 1.0, 1.0],
                   "The default scene's 15 spheres with LAMBERT materials (ka 0.1, kd 0.45) "
                   "and one directional light: diffuse and ambient only.")
    return doc, {"vertices": sph["vcount"], "triangles": sph["tcount"],
                 "instances": len(meshes), "yfov": yfov}


def every_term_scene():
    """Nine spheres using every term and light type vkphong has: Phong and
    Blinn highlights, Schlick W(theta), transmission, emission, a double-sided
    material; point (1/d^2 with range), smooth and Warn spots with custom
    attenuation, a directional light and a 2x2-sample rectangle light."""
    g = Gltf()
    sph = g.sphere(64, 32)
    eye_z, aspect = 12.0, 1.3333333

    def material(r, c):
        k = r * 3 + c
        m = phong_material("every_term_%d" % k, [0.1, 0.1, 0.1, 1.0],
                           [0.3 + 0.05 * c, 0.35, 0.45 - 0.05 * r, 1.0], [0.5, 0.5, 0.5, 1.0],
                           [10, 40, 120][c])
        if k % 2:
            m["extensions"]["KHR_materials_common"]["technique"] = "BLINN"
        extras = {}
        if k in (1, 4, 7):
            extras["specularWeight"] = "schlick"
        if k in (2, 5, 8):
            extras.update({"kt": 0.4, "nt": 8.0, "eta": [1.0, 1.05]})
        if k == 3:
            m["extensions"]["KHR_materials_common"]["values"]["emission"] = [0.05, 0.02, 0.0, 1.0]
        if k == 6:
            m["doubleSided"] = True
        if extras:
            m["extras"] = extras
        return m
    materials, meshes, nodes, centres = sphere_grid(g, sph, 3, 3, 2.5, material)
    yfov = yfov_for(centres, 1.0, eye_z, aspect, 1.1)
    lights = [
        {"name": "point", "type": "point", "color": [1.0, 0.9, 0.8], "intensity": 60.0, "range": 30.0},
        {"name": "smooth_spot", "type": "spot", "color": [0.8, 0.9, 1.0], "intensity": 80.0,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}},
        {"name": "warn_spot", "type": "spot", "color": [1.0, 1.0, 1.0], "intensity": 1.0,
         "spot": {"outerConeAngle": 0.7}, "extras": {"spotExponent": 20.0, "attenuation": [1.0, 0.05, 0.0]}},
        {"name": "sun", "type": "directional", "color": [1.0, 1.0, 1.0], "intensity": 0.3},
        {"name": "panel", "type": "point", "color": [1.0, 1.0, 1.0], "intensity": 40.0,
         "extras": {"shape": {"type": "rect", "size": [2.0, 1.0], "samples": [2, 2]}}},
        {"name": "backlight", "type": "point", "color": [1.0, 1.0, 1.0], "intensity": 200.0},
    ]
    def node(name, light, translation, rotation=None):
        n = {"name": name, "translation": [rnd(v) for v in translation],
             "extensions": {"KHR_lights_punctual": {"light": light}}}
        if rotation:
            n["rotation"] = rotation
        return n
    light_nodes = [node("point", 0, (-5.0, 5.0, 8.0)),
                   node("smooth_spot", 1, (0.0, 0.0, 10.0)),
                   node("warn_spot", 2, (3.0, -3.0, 6.0), [0.2297529, 0.2297529, 0.0, 0.9457]),
                   node("sun", 3, (0.0, 0.0, 0.0), [-0.1, 0.2, 0.0, 0.9746794]),
                   node("panel", 4, (4.0, 4.0, 6.0)),
                   node("backlight", 5, (0.0, 0.0, -10.0))]
    doc = document(g, materials, meshes, [camera_node("camera", (0.0, 0.0, eye_z), yfov, aspect)] + light_nodes + nodes,
                   lights, "every_term", [0.3, 0.3, 0.3],
                   "Nine spheres using every term and light type: Phong and Blinn, Schlick, "
                   "transmission, emission, double-sided; point with range, smooth spot, Warn spot "
                   "with custom attenuation, directional, a 2x2 rectangle light, a back light.")
    return doc, {"vertices": sph["vcount"], "triangles": sph["tcount"],
                 "instances": len(meshes), "yfov": yfov}


SCENES = [("default.gltf", default_scene),
          ("shading_compare.gltf", shading_compare_scene),
          ("lambert.gltf", lambert_scene),
          ("every_term.gltf", every_term_scene)]


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1] in ("-h", "--help")):
        sys.stderr.write("usage: %s [OUTDIR]\n" % os.path.basename(argv[0]))
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    outdir = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(here), "scenes")
    os.makedirs(outdir, exist_ok=True)
    for fname, build in SCENES:
        doc, info = build()
        text = json.dumps(doc, indent=1, ensure_ascii=True, allow_nan=False) + "\n"
        path = os.path.join(outdir, fname)
        with open(path, "w", encoding="ascii", newline="\n") as f:
            f.write(text)
        print("%s: %d bytes, sphere %d vertices / %d triangles x %d, yfov %.4f"
              % (path, len(text), info["vertices"], info["triangles"],
                 info["instances"], info["yfov"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
