#!/usr/bin/env bash
# The vertex-cache lever: the same meshes drawn indexed as built and after
# meshoptimizer's vertex-cache optimiser (vkphong bench --vertex-cache), A/B
# interleaved ROUNDS times; prints gpu median and vs_invocations per run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vkphong=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}  # the binary: tools/README.md
rounds=${1:-3}
for r in $(seq "$rounds"); do
  for vc in "" --vertex-cache; do
    $vkphong bench sphere:200000 torus:200000 --shading gouraud,phong --size 1920x1080 --frames 7 --no-error --quiet $vc \
      --json /tmp/vc.json >/dev/null
    python3 -c "
import json,sys
for r in json.load(open('/tmp/vc.json'))['runs']:
    print('round $r', 'optimised' if r['vertex_cache_optimised'] else 'as built', r['scene'], r['shading'], 'vs', r['vs_invocations'], 'gpu_ms', round(r['gpu_ms']['median'],2))"
  done
done
