#!/usr/bin/env python3
"""docs/regression.md's CI examples are copy-paste ready: the GitHub Actions
and GitLab files parse as YAML (python3-yaml), the Bazel BUILD file parses as
Starlark (with Python's ast: Starlark's syntax is a subset of Python's), the
shard counts agree within each example, each has a job that merges with
`vkphong regress --merge` and one on a GPU runner (per-device goldens: it
runs the manifest with no simulated device key), and every option they pass to `vkphong regress`
is one `vkphong regress --help` names (when the binary is given).
usage: ci_examples_test.py REPO_ROOT [VKPHONG_BINARY]; exit 77 without python3-yaml."""
import ast
import re
import subprocess
import sys

root = sys.argv[1]
try:
    import yaml
except ImportError:
    print("SKIP: python3-yaml not installed (tools/setup.sh test installs it)")
    sys.exit(77)

doc = open(root + "/docs/regression.md").read()
blocks = {}
fenced = re.findall(r"```(\w+)\n(.*?)```", doc, re.S)
for lang, body in fenced:
    # Named by its first comment line (after a #! line, if any).
    first = [line for line in body.split("\n")[:2] if not line.startswith("#!")][0]
    if first.startswith("# "):
        blocks[first[2:].strip()] = (lang, body)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def block(name, lang):
    if name not in blocks or blocks[name][0] != lang:
        fail("docs/regression.md has no ```%s block starting with '# %s'" % (lang, name))
    return blocks[name][1]


regress_help = None
if len(sys.argv) > 2:
    regress_help = subprocess.run([sys.argv[2], "regress", "--help"], capture_output=True, text=True).stdout


def check_commands(where, lines):
    merges = 0
    for line in lines:
        if "vkphong regress" not in line:
            continue
        merges += "--merge" in line
        for opt in re.findall(r"(?<![\w-])(--?[a-z][a-z-]*)", line.split("vkphong regress", 1)[1]):
            if regress_help is not None and not re.search(r"(^|[ ,])%s\b" % re.escape(opt), regress_help, re.M):
                fail("%s: vkphong regress %s is not in vkphong regress --help" % (where, opt))
    if not merges:
        fail("%s: no job runs vkphong regress --merge" % where)


# GitHub Actions: a matrix job passing --shard I/N with N = the matrix's size, and a merging job after it.
gh = yaml.safe_load(block(".github/workflows/regress.yml", "yaml"))
jobs = gh["jobs"]
shards = jobs["regress"]["strategy"]["matrix"]["shard"]
runs = [s["run"] for j in jobs.values() for s in j["steps"] if "run" in s]
n = {int(m) for r in runs for m in re.findall(r"--shard \$\{\{ matrix.shard \}\}/(\d+)", r)}
if n != {len(shards)} or sorted(shards) != list(range(len(shards))):
    fail("GitHub Actions: matrix %s but --shard .../%s" % (shards, n))
if jobs["report"]["needs"] != "regress":
    fail("GitHub Actions: the report job does not wait for the shards")
gpu = [j for j in jobs.values() if "gpu" in j.get("runs-on", [])]
if len(gpu) != 1 or not any("vkphong regress tests/goldens/manifest.json" in s.get("run", "") for s in gpu[0]["steps"]):
    fail("GitHub Actions: expected one job on a gpu runner running the manifest (per-device goldens)")
check_commands("GitHub Actions", runs)
print("ok: GitHub Actions example parses; matrix of %d = --shard I/%d; merged by the report job" % (len(shards), len(shards)))

# GitLab: a parallel: N job writing a folder per CI_NODE_INDEX, and a job merging them.
gl = yaml.safe_load(block(".gitlab-ci.yml", "yaml"))
par = [k for k, j in gl.items() if isinstance(j, dict) and "parallel" in j]
if len(par) != 1 or not isinstance(gl[par[0]]["parallel"], int):
    fail("GitLab: expected one job with parallel: N")
script = [line for j in gl.values() if isinstance(j, dict) for line in j.get("script", [])]
if not any("$CI_NODE_INDEX" in line for line in gl[par[0]]["script"]):
    fail("GitLab: the parallel jobs' output folders do not differ by $CI_NODE_INDEX (artifacts would collide)")
if not any(par[0] in j.get("needs", []) for j in gl.values() if isinstance(j, dict)):
    fail("GitLab: no job needs the parallel job")
for name, j in gl.items():  # the JUnit report is what GitLab shows in merge requests
    if isinstance(j, dict) and any("vkphong regress" in line for line in j.get("script", [])):
        if not str(j.get("artifacts", {}).get("reports", {}).get("junit", "")).endswith("junit.xml"):
            fail("GitLab: job %s has no artifacts:reports:junit naming its junit.xml" % name)
gpu = [j for j in gl.values() if isinstance(j, dict) and "gpu" in j.get("tags", [])]
if len(gpu) != 1 or not any("vkphong regress tests/goldens/manifest.json" in line for line in gpu[0]["script"]):
    fail("GitLab: expected one job tagged gpu running the manifest (per-device goldens)")
check_commands("GitLab", script)
print("ok: GitLab example parses; parallel: %d, a folder per CI_NODE_INDEX, merged" % gl[par[0]]["parallel"])

# VKPHONG_REGRESS_DEVICE simulates a device for tests: no copy-paste example may set it.
if "VKPHONG_REGRESS_DEVICE" in "".join(b for _, b in fenced):
    fail("a CI example sets VKPHONG_REGRESS_DEVICE, which is for tests only")

# Bazel: a sh_test with shard_count; the script it runs; the merge over shard_*_of_N.
tree = ast.parse(block("BUILD.bazel", "starlark"))
calls = [c for c in ast.walk(tree) if isinstance(c, ast.Call) and getattr(c.func, "id", "") == "sh_test"]
kw = {k.arg: k.value for c in calls for k in c.keywords}
if len(calls) != 1 or not isinstance(kw.get("shard_count"), ast.Constant):
    fail("Bazel: expected one sh_test with a shard_count")
count = kw["shard_count"].value
src = ast.literal_eval(kw["srcs"])[0]
script = block(src, "sh")
if "$XML_OUTPUT_FILE" not in script:
    fail("Bazel: %s does not give Bazel the JUnit file" % src)
merge = [b for _, b in fenced if "bazel-testlogs" in b]
if not merge or "shard_*_of_%d" % count not in merge[0]:
    fail("Bazel: no merge over bazel-testlogs/.../shard_*_of_%d" % count)
check_commands("Bazel", script.splitlines() + merge[0].splitlines())
print("ok: Bazel BUILD parses as Starlark; sh_test shard_count = %d; %s hands over the JUnit file; merged" % (count, src))
