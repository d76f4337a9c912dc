#!/usr/bin/env python3
"""Renders every glTF file of a folder that has a glTF-Validator report beside it
(FILE.report.json, as in the validator's own test/ folder) and sorts the outcomes.

  tools/validator_sweep.py FOLDER [--vkphong BINARY (default: $VKPHONG, else build/vkphong)] [--jobs 2] [--list]

A file the validator reports without errors must render (exit 0), or be refused
only for a documented policy (POLICY below: remote URLs, files outside the
scene's folder). A file with errors must end with exit 0 or one clean error line.
"Clean" means: exactly one stderr line starting "vkphong: error: ", status 1 or 2,
printable UTF-8 only, and none of the loader library's own phrases (RAW below).
Anything else (a crash, a signal, a raw tinygltf/nlohmann message, several error
lines, a timeout) is a defect. Prints a summary and, with --list, every defect.
Exit status 1 when there is a defect, so the sweep can gate a run.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys
import tempfile

# Refusals that are a documented policy (docs/robustness.md), not a defect.
POLICY = ("a URL: external files must lie inside the scene's folder",
          "external files must lie inside the scene's folder")
# The loader library's words: a user should never see them.
RAW = ("json.exception", "File not found", "'uri' is missing", "Invalid `", "Unsupported `type`",
       "invalid bufferView", "tinygltf", "Failed to", "stbi", "Neither required")


def run(vkphong, path, timeout):
    with tempfile.TemporaryDirectory(prefix="vkphong-sweep-") as out:
        try:
            p = subprocess.run([vkphong, "render", str(path), "--size", "32x32", "-o", os.path.join(out, "o.exr")],
                               capture_output=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return "timeout", ""
    err = p.stderr
    try:
        text = err.decode("utf-8")
    except UnicodeDecodeError:
        return "raw-bytes", repr(err[:200])
    if any(ord(c) < 32 and c not in "\n" for c in text):
        return "raw-bytes", repr(text[:200])
    errors = [l for l in text.splitlines() if l.startswith("vkphong: error: ")]
    if p.returncode == 0:
        return ("ok" if not errors else "error-on-success"), text.strip()
    if p.returncode < 0 or p.returncode > 2:
        return "crash", "status %d: %s" % (p.returncode, text.strip()[-300:])
    if len(errors) != 1 or any(l and not l.startswith("vkphong: ") for l in text.splitlines()):
        return "not-one-line", text.strip()
    line = errors[0]
    if any(r in line for r in RAW):
        return "raw-message", line
    if any(r in line for r in POLICY):
        return "policy", line
    return "refused", line


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder")
    # The binary: --vkphong, else $VKPHONG, else $VKPHONG_BUILD_DIR/vkphong, else build/vkphong (tools/README.md).
    build = os.environ.get("VKPHONG_BUILD_DIR") or str(pathlib.Path(__file__).resolve().parent.parent / "build")
    ap.add_argument("--vkphong", default=os.environ.get("VKPHONG") or os.path.join(build, "vkphong"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--list", action="store_true", help="print every defect and refusal of a valid file")
    a = ap.parse_args()

    cases = []
    for report in sorted(pathlib.Path(a.folder).rglob("*.report.json")):
        scene = report.with_name(report.name[: -len(".report.json")])
        if scene.suffix not in (".gltf", ".glb") or not scene.is_file():
            continue
        errors = json.loads(report.read_text())["issues"]["numErrors"]
        cases.append((scene, errors == 0))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        outcomes = list(pool.map(lambda c: run(a.vkphong, c[0], a.timeout), cases))

    counts = {}
    defects = []
    for (scene, valid), (kind, msg) in zip(cases, outcomes):
        group = "valid" if valid else "invalid"
        counts.setdefault(group, {}).setdefault(kind, 0)
        counts[group][kind] += 1
        bad = kind not in ("ok", "policy") if valid else kind not in ("ok", "refused", "policy")
        if bad:
            defects.append((group, kind, scene, msg))
    for group in ("valid", "invalid"):
        c = counts.get(group, {})
        print("%-7s %4d files: %s" % (group, sum(c.values()), ", ".join("%s %d" % kv for kv in sorted(c.items()))))
    print("defects: %d" % len(defects))
    if a.list:
        for group, kind, scene, msg in defects:
            print("%s %s %s\n    %s" % (group, kind, os.path.relpath(scene, a.folder), msg.replace("\n", "\n    ")))
    return 1 if defects else 0


if __name__ == "__main__":
    sys.exit(main())
