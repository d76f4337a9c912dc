#!/usr/bin/env bash
# The issue's measurements of scene-driven specialisation, reproducible:
#  1. time to first image (whole process) with a cold and a warm cache, median of N;
#     "cold" is a fresh XDG_CACHE_HOME, which empties vkphong's pipeline cache and
#     Mesa's own shader cache (it lives there too);
#  2. pipelines built per scene and their creation time, cold and warm;
#  3. frame time of the specialised pipelines against --uber, side by side in one
#     bench run (frames interleaved), on a Lambert-only scene, the default scene
#     and a scene using every term.
# Usage: tools/measure-specialization.sh [RUNS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}  # the binary: tools/README.md
runs=${1:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenes=(lambert default every_term)

stats() { sort -g | awk '{a[NR]=$1} END {printf "median %s ms (min %s, max %s)", a[int((NR+1)/2)], a[1], a[NR]}'; }
ms_now() { date +%s%N; }

echo "== 1, 2: time to first image and pipeline creation, ${runs} runs each, 1024x768"
for scene in "${scenes[@]}"; do
  for mode in cold warm; do
    warm_home="$tmp/warm-$scene"
    if [ $mode = warm ]; then mkdir -p "$warm_home"; XDG_CACHE_HOME=$warm_home "$bin" render "$root/scenes/$scene.gltf" -o "$tmp/x.exr" 2>/dev/null; fi
    walls=() creates=()
    for ((i = 0; i < runs; i++)); do
      home=$warm_home
      [ $mode = cold ] && { home="$tmp/cold-$scene-$i"; mkdir -p "$home"; }
      start=$(ms_now)
      line=$(XDG_CACHE_HOME=$home "$bin" render "$root/scenes/$scene.gltf" -o "$tmp/x.exr" --size 1024x768 --timings 2>&1 | grep "pipeline(s)")
      end=$(ms_now)
      walls+=($(( (end - start) / 1000000 )))
      creates+=("$(sed -n 's/.* \([0-9]*\) pipeline(s) in \([0-9.]*\) ms.*/\2/p' <<<"$line")")
      count=$(sed -n 's/.* \([0-9]*\) pipeline(s) in.*/\1/p' <<<"$line")
    done
    printf '%-11s %-4s whole process %s; %s pipeline(s), creation %s\n' "$scene" "$mode" \
      "$(printf '%s\n' "${walls[@]}" | stats)" "$count" "$(printf '%s\n' "${creates[@]}" | stats)"
  done
done

echo
echo "== 3: frame time, specialised vs --uber, interleaved in one bench run (1024x768, 15 frames after 3)"
paths=()
for scene in "${scenes[@]}"; do paths+=("$root/scenes/$scene.gltf"); done
"$bin" bench "${paths[@]}" --size 1024x768 --frames 15 --warmup 3 --pipelines specialised,uber --no-error --quiet \
  --json "$tmp/bench.json" >/dev/null
python3 - "$tmp/bench.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
by = {}
for r in runs:
    by.setdefault((r["scene"].split("/")[-1], r["shading"]), {})[r["pipeline"]] = r
print("%-18s %-8s %22s %22s %8s" % ("scene", "shading", "specialised gpu ms", "uber gpu ms", "ratio"))
for (scene, shading), p in sorted(by.items()):
    s, u = p["specialised"]["gpu_ms"], p["uber"]["gpu_ms"]
    print("%-18s %-8s %8.2f [%5.2f-%6.2f] %8.2f [%5.2f-%6.2f] %8.3f" % (scene, shading, s["median"], s["min"], s["max"],
          u["median"], u["min"], u["max"], s["median"] / u["median"]))
PY
