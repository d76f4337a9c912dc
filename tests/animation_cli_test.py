#!/usr/bin/env python3
"""vkphong render/info with animations, end to end, on a generated file (a
square translating from x = -2 at t = 0 to x = 2 at t = 1; an orthographic
camera): the pose note on stderr; --times with --orbit and a frame template
writes one EXR and PNG per frame, no temporaries; frame 0 equals the still at
t = 0 and differs from t = 1 (the closed-form positions are checked by the
device tests, animated_render_test.cpp); a missing template,
a bad --times, an unknown --animation are one error line, exit 2, no file;
info lists the animation with its duration and target.

usage: animation_cli_test.py VKPHONG_BINARY
Exit 0: all pass; 1: a failure; 77: no Vulkan device (skip).
"""
import base64
import glob
import json
import os
import struct
import subprocess
import sys
import tempfile

BIN = sys.argv[1]
tmp = tempfile.mkdtemp()
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def square_file(path):
    pos = [-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0]
    idx = [0, 1, 2, 0, 2, 3]
    times = [0.0, 1.0]
    moves = [-2, 0, 0, 2, 0, 0]
    blob = struct.pack("<12f", *pos) + struct.pack("<6I", *idx) + struct.pack("<2f", *times) + struct.pack("<6f", *moves)
    views = [(0, 48), (48, 24), (72, 8), (80, 24)]
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "name": "square"}, {"camera": 0, "translation": [0, 0, 5]}],
        "cameras": [{"type": "orthographic", "orthographic": {"xmag": 4, "ymag": 4, "znear": 0.1, "zfar": 50}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
            {"bufferView": 1, "componentType": 5125, "count": 6, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
            {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"},
        ],
        "animations": [{"name": "slide", "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                        "samplers": [{"input": 2, "output": 3}]}],
    }
    with open(path, "w") as f:
        json.dump(doc, f)


def run(*args):
    return subprocess.run([BIN, *args], capture_output=True, text=True)


scene = os.path.join(tmp, "slide.gltf")
square_file(scene)
probe = run("render", scene, "-o", os.path.join(tmp, "probe.exr"), "--size", "32x32")
if probe.returncode != 0 and "Vulkan" in probe.stderr:
    print("SKIP: no Vulkan device:", probe.stderr.strip())
    sys.exit(77)
check(probe.returncode == 0, "a still renders: " + probe.stderr)
check('animations[0] "slide" at t = 0 s' in probe.stderr, "the pose is said on stderr: " + probe.stderr)

seq = run("render", scene, "-o", os.path.join(tmp, "f.{frame:03}.exr"), "--png", os.path.join(tmp, "f.{frame:03}.png"),
          "--size", "32x32", "--times", "0:1:3", "--orbit", "2")
check(seq.returncode == 0, "a sequence renders: " + seq.stderr)
exrs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(tmp, "f.*.exr")))
check(exrs == ["f.%03d.exr" % i for i in range(6)], "3 times x 2 views = 6 frames named by the template: %s" % exrs)
check(len(glob.glob(os.path.join(tmp, "f.*.png"))) == 6, "a PNG per frame")
check(not glob.glob(os.path.join(tmp, ".f.*")), "no temporaries left")

# The frames differ where the square moved: frame 0 (t = 0) and frame 4 (t = 1, same view) are not equal.
d = run("diff", os.path.join(tmp, "f.000.exr"), os.path.join(tmp, "f.004.exr"))
check(d.returncode != 0, "t = 0 and t = 1 draw different images")
# Frame 0 is the still at t = 0 (the same pose, camera and size): identical.
d = run("diff", os.path.join(tmp, "f.000.exr"), os.path.join(tmp, "probe.exr"))
check(d.returncode == 0, "frame 0 of the sequence is the still at t = 0: " + d.stdout[-300:])

for args, what in [
    (["--times", "0:1:3"], "a sequence without a frame template"),
    (["--times", "0:1"], "--times without COUNT"),
    (["--times", "0:x:3"], "--times with a bad END"),
    (["--time", "1", "--times", "0:1:2"], "--time with --times"),
    (["--animation", "walk"], "an unknown animation name"),
    (["--animation", "3"], "an animation index past the file's"),
]:
    out = os.path.join(tmp, "bad.exr")
    r = run("render", scene, "-o", out, "--size", "16x16", *args)
    lines = [l for l in r.stderr.splitlines() if l.startswith("vkphong: error:")]
    check(r.returncode == 2 and len(lines) == 1, "%s: exit %d, stderr %r" % (what, r.returncode, r.stderr))
    check(not os.path.exists(out), what + ": no output file")

info = run("info", scene)
check(info.returncode == 0, "info runs: " + info.stderr)
check('[0] "slide": 0 to 1 s (duration 1 s), 1 channel(s): nodes[0] "square" (translation)' in info.stdout,
      "info lists the animation: " + info.stdout[-400:])
j = json.loads(run("info", scene, "--json", "--time", "0.5").stdout)
check(j["animations"][0]["duration"] == 1 and j["pose"] == 'animations[0] "slide" at t = 0.5 s', "info --json: %s" % j.get("pose"))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
