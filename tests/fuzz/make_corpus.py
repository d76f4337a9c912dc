#!/usr/bin/env python3
"""Writes the fuzzer's hand-made seed corpus (tests/fuzz/corpus/): small glTF and
GLB files that reach each part of the loader; and tests/fuzz/crashes/: one
reproducer of each loader bug found so far (docs/robustness.md), which the
crash replay test loads and which must be rejected with a vkphong::Error.
Deterministic; rerun after editing. tools/fuzz.sh adds scenes/*.gltf and, when
present, the shared test assets; it also seeds from crashes/."""
import base64, json, os, struct, zlib

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "corpus")
crashes = os.path.join(here, "crashes")
os.makedirs(out, exist_ok=True)
os.makedirs(crashes, exist_ok=True)

pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
idx = struct.pack("<4H", 0, 1, 2, 0)  # 3 indices + padding
nrm = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
col = struct.pack("<12B", 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255)
buf = pos + idx  # 44 bytes, the same as the fuzzer's buffer.bin


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


def base(uri=None, extra_bytes=b""):
    b = buf + extra_bytes
    d = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "buffers": [{"byteLength": len(b), "uri": uri if uri is not None else data_uri(b)}],
    }
    return d


def write(name, doc, folder=out):
    with open(os.path.join(folder, name), "w") as f:
        json.dump(doc, f, separators=(",", ":"), sort_keys=True)


write("triangle.gltf", base())
write("external.gltf", base(uri="buffer.bin"))

# Normals, colours, texcoords, a pbr material, a camera and punctual lights.
extra = nrm + uv + col
d = base(extra_bytes=extra)
o = len(buf)
d["bufferViews"] += [{"buffer": 0, "byteOffset": o, "byteLength": 36},
                     {"buffer": 0, "byteOffset": o + 36, "byteLength": 24},
                     {"buffer": 0, "byteOffset": o + 60, "byteLength": 12}]
d["accessors"] += [{"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"},
                   {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC2"},
                   {"bufferView": 4, "componentType": 5121, "normalized": True, "count": 3, "type": "VEC4"}]
d["meshes"][0]["primitives"][0]["attributes"].update({"NORMAL": 2, "TEXCOORD_0": 3, "COLOR_0": 4})
d["meshes"][0]["primitives"][0]["material"] = 0
d["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.5, 1], "metallicFactor": 0.2,
                                            "roughnessFactor": 0.5},
                   "emissiveFactor": [0.1, 0, 0], "doubleSided": True, "extras": {"shading": "gouraud"}}]
d["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100, "aspectRatio": 1.5}},
                {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 10}}]
d["extensionsUsed"] = ["KHR_lights_punctual"]
d["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"type": "point", "color": [1, 1, 1], "intensity": 2, "range": 10, "extras": {"attenuation": [1, 0.1, 0.01]}},
    {"type": "spot", "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}, "extras": {"spotExponent": 4}},
    {"type": "directional", "intensity": 1}]}}
d["nodes"] = [{"mesh": 0, "children": [1, 2, 3]},
              {"camera": 0, "translation": [0, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
              {"camera": 1, "rotation": [0, 0.7071, 0, 0.7071], "extensions": {"KHR_lights_punctual": {"light": 1}}},
              {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1], "scale": [1, 2, 1],
               "extensions": {"KHR_lights_punctual": {"light": 2}}}]
d["scenes"][0]["extras"] = {"ambient": [0.1, 0.1, 0.1]}
write("attributes.gltf", d)

# A 2x2 PNG base colour texture with a sampler.
def png(w, h):
    raw = b"".join(b"\x00" + bytes([255, 0, 0, 255] * w) for _ in range(h))
    def chunk(t, p):
        return struct.pack(">I", len(p)) + t + p + struct.pack(">I", zlib.crc32(t + p))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
t = json.loads(json.dumps(d))
t["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(png(2, 2)).decode()}]
t["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33071}]
t["textures"] = [{"source": 0, "sampler": 0}]
t["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0, "texCoord": 0}
t["materials"][0]["alphaMode"] = "MASK"
write("textured.gltf", t)

# KHR_materials_common: a material and the four light types.
c = base()
c["extensionsUsed"] = ["KHR_materials_common"]
c["materials"] = [{"extensions": {"KHR_materials_common": {
    "technique": "BLINN", "values": {"diffuse": [0.5, 0.5, 0.5, 1], "specular": [1, 1, 1, 1], "shininess": [20],
                                     "ambient": [0.1, 0.1, 0.1, 1], "transparency": 1}}}}]
c["meshes"][0]["primitives"][0]["material"] = 0
c["extensions"] = {"KHR_materials_common": [
    {"type": "ambient", "ambient": {"color": [0.2, 0.2, 0.2]}},
    {"type": "directional", "directional": {"color": [1, 1, 1, 1]}},
    {"type": "point", "point": {"color": [1, 1, 1], "constantAttenuation": 1, "linearAttenuation": 0.5,
                                "quadraticAttenuation": 0.1}},
    {"type": "spot", "spot": {"color": [1, 1, 1], "falloffAngle": 1.0, "falloffExponent": 4}}]}
c["nodes"] = [{"mesh": 0, "children": [1, 2, 3, 4]}] + [
    {"translation": [0, 0, i + 1], "extensions": {"KHR_materials_common": {"light": i}}} for i in range(4)]
write("materials_common.gltf", c)

# Sparse accessor, strip and fan, non-indexed, a second scene, no "scene".
s = base(extra_bytes=struct.pack("<2H", 1, 2) + struct.pack("<6f", 5, 5, 5, 6, 6, 6))
o = len(buf)
s["bufferViews"] += [{"buffer": 0, "byteOffset": o, "byteLength": 4},
                     {"buffer": 0, "byteOffset": o + 4, "byteLength": 24}]
s["accessors"][0]["sparse"] = {"count": 2, "indices": {"bufferView": 2, "componentType": 5123},
                               "values": {"bufferView": 3}}
s["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 5},
                                {"attributes": {"POSITION": 0}, "mode": 6},
                                {"attributes": {"POSITION": 0}, "mode": 1}]
s["scenes"].append({"nodes": [1]})
s["nodes"].append({"mesh": 0, "scale": [-1, 1, 1]})
del s["scene"]
write("sparse_strips.gltf", s)

# GLB: the triangle with its buffer in the BIN chunk.
g = base()
del g["buffers"][0]["uri"]
js = json.dumps(g, separators=(",", ":")).encode()
js += b" " * (-len(js) % 4)
body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(buf), 0x004E4942) + buf
with open(os.path.join(out, "triangle.glb"), "wb") as f:
    f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)

# The loader bugs found so far (docs/robustness.md, "Runs and findings"), one
# reproducer each; tests/loader_test.cpp checks each error message.
# An accessor count near 2^62: its output was allocated before the bounds check.
a = base()
a["accessors"][0]["count"] = 1 << 62
write("accessor_count_past_its_view.gltf", a, crashes)
# Sparse indices of type BYTE were read as 4 bytes each, past the end of their view.
b = base(extra_bytes=struct.pack("<b3x", 1))
b["bufferViews"].append({"buffer": 0, "byteOffset": len(buf), "byteLength": 1})
b["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 2, "componentType": 5120},
                               "values": {"bufferView": 0}}
write("sparse_indices_of_type_byte.gltf", b, crashes)
# 40 nodes, each listing the next twice: 2^40 instances from a tiny file.
n = base()
n["nodes"] = [{"children": [i + 1, i + 1]} for i in range(40)] + [{"mesh": 0}]
write("node_instance_explosion.gltf", n, crashes)
# JSON nested 100 000 deep overflowed tinygltf's recursion (written as text: json.dump recurses too).
with open(os.path.join(crashes, "deeply_nested_json.gltf"), "w") as f:
    f.write('{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}")
