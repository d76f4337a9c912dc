#!/usr/bin/env bash
# Many frames in one process against one process per frame: whole-process wall
# times of `render --times 0:END:N` (RUNS runs, median) and of N separate
# `render --time t` runs (each timed; median and sum). Prints both and the ratio.
# Usage: tools/measure-sequence.sh SCENE.gltf [N=100] [SIZE=512x512] [RUNS=3] [END=2]
# (docs/scene-format.md, "Many frames"; e.g. CesiumMan, whose one animation lasts 2 s).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}  # the binary: tools/README.md
[ $# -ge 1 ] || { echo "measure-sequence.sh: error: give a scene file" >&2; exit 2; }
scene=$1 n=${2:-100} size=${3:-512x512} runs=${4:-3} end=${5:-2}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
"$bin" render "$scene" -o "$tmp/warm.exr" --size "$size" 2>/dev/null  # the pipeline cache warm for both
for r in $(seq "$runs"); do
  s=$(now); "$bin" render "$scene" -o "$tmp/seq.{frame:04}.exr" --size "$size" --times "0:$end:$n" 2>/dev/null
  echo "$(now) - $s" | bc
done >"$tmp/one"
for i in $(seq 0 $((n - 1))); do
  t=$(echo "scale=6; $end * $i / ($n - 1)" | bc)
  s=$(now); "$bin" render "$scene" -o "$tmp/f$i.exr" --size "$size" --time "$t" 2>/dev/null
  echo "$(now) - $s" | bc
done >"$tmp/each"
one=$(median <"$tmp/one") each=$(median <"$tmp/each") sum=$(paste -sd+ "$tmp/each" | bc)
echo "one process, $n frames: median of $runs runs $one s ($(paste -sd' ' "$tmp/one"))"
echo "separate processes: median $each s per frame, $n x median $(echo "$n * $each" | bc) s, sum $sum s"
echo "ratio one / (n x median): $(echo "scale=3; $one / ($n * $each)" | bc)"
