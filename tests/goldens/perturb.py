#!/usr/bin/env python3
"""Writes a perturbed copy of a shipped glTF scene for the sensitivity test
(tests/regress_sensitivity_test.sh, docs/regression.md).

usage: perturb.py KIND AMOUNT IN.gltf OUT.gltf
KIND:
  exponent  every material's specular exponent (KHR_materials_common shininess)
            times (1 + AMOUNT), e.g. 0.01: +1 %
  light     the first punctual light's node moved by AMOUNT times the scene size
            (the diagonal of the bounding box of all mesh nodes) along +X
  normals   the first mesh's normals flipped (a negated copy of its NORMAL
            accessor is appended to the buffer; the other meshes keep theirs);
            AMOUNT is ignored
Prints one line saying what changed.
"""
import base64
import json
import math
import struct
import sys


def load_buffer(doc):
    uri = doc["buffers"][0]["uri"]
    head, data = uri.split(",", 1)
    assert head.endswith(";base64"), "expected an embedded base64 buffer"
    return head, bytearray(base64.b64decode(data))


def scene_size(doc):
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for node in doc["nodes"]:
        if "mesh" not in node:
            continue
        t = node.get("translation", [0, 0, 0])
        s = node.get("scale", [1, 1, 1])
        assert "matrix" not in node and "rotation" not in node, "only translated/scaled mesh nodes are handled"
        for prim in doc["meshes"][node["mesh"]]["primitives"]:
            acc = doc["accessors"][prim["attributes"]["POSITION"]]
            for k in range(3):
                a, b = t[k] + s[k] * acc["min"][k], t[k] + s[k] * acc["max"][k]
                lo[k], hi[k] = min(lo[k], a, b), max(hi[k], a, b)
    return math.dist(lo, hi)


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    kind, amount, src, dst = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4]
    doc = json.load(open(src))
    if kind == "exponent":
        for m in doc["materials"]:
            v = m["extensions"]["KHR_materials_common"]["values"]
            v["shininess"] = v["shininess"] * (1 + amount)
        what = "shininess x %g in %d materials" % (1 + amount, len(doc["materials"]))
    elif kind == "light":
        size = scene_size(doc)
        node = next(n for n in doc["nodes"] if "KHR_lights_punctual" in n.get("extensions", {}))
        node["translation"][0] += amount * size
        what = "light node %r moved by %.6g (%g of the scene size %.4g) along +X" % (node.get("name"), amount * size, amount, size)
    elif kind == "normals":
        head, buf = load_buffer(doc)
        prim = doc["meshes"][0]["primitives"][0]
        acc = doc["accessors"][prim["attributes"]["NORMAL"]]
        view = doc["bufferViews"][acc["bufferView"]]
        assert acc["componentType"] == 5126 and acc["type"] == "VEC3" and view.get("byteStride", 12) == 12
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        n = acc["count"] * 3
        values = struct.unpack_from("<%df" % n, buf, start)
        while len(buf) % 4:
            buf.append(0)
        offset = len(buf)
        buf += struct.pack("<%df" % n, *[-v for v in values])
        doc["buffers"][0]["uri"] = head + "," + base64.b64encode(bytes(buf)).decode()
        doc["buffers"][0]["byteLength"] = len(buf)
        doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": n * 4, "target": 34962})
        flipped = dict(acc, bufferView=len(doc["bufferViews"]) - 1, byteOffset=0)
        flipped.pop("min", None)
        flipped.pop("max", None)
        doc["accessors"].append(flipped)
        prim["attributes"]["NORMAL"] = len(doc["accessors"]) - 1
        what = "normals of mesh %r flipped" % doc["meshes"][0].get("name")
    else:
        sys.exit("unknown perturbation %r (exponent, light, normals)" % kind)
    with open(dst, "w") as f:
        json.dump(doc, f)
    print(what)


if __name__ == "__main__":
    main()
