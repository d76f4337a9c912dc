#!/usr/bin/env bash
# Measures the README's render command for the default scene at 1024x768: the
# whole process (what the user waits for), median and min-max of N runs (default 5),
# and the GPU time of the draw (timestamp queries, reported by --timings).
# Usage: tools/measure-render.sh [RUNS] [extra render options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}  # the binary: tools/README.md
runs=${1:-5}
shift || true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" render "$root/scenes/default.gltf" -o "$out/warm.exr" --size 1024x768 "$@" 2>/dev/null  # warm the disk caches
wall=() gpu=()
for ((i = 0; i < runs; i++)); do
  start=$(date +%s%N)
  line=$("$bin" render "$root/scenes/default.gltf" -o "$out/x.exr" --size 1024x768 --timings "$@" 2>&1 >/dev/null | grep "gpu draw")
  end=$(date +%s%N)
  wall+=($(( (end - start) / 1000000 )))
  gpu+=("$(sed -n 's/.*gpu draw \([0-9.]*\) ms.*/\1/p' <<<"$line")")
done
stats() { sort -g | awk '{a[NR]=$1} END {printf "median %s, min %s, max %s", a[int((NR+1)/2)], a[1], a[NR]}'; }
echo "whole process (ms, $runs runs): $(printf '%s\n' "${wall[@]}" | stats)"
echo "gpu draw (ms, $runs runs):      $(printf '%s\n' "${gpu[@]}" | stats)"
