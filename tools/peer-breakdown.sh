#!/usr/bin/env bash
# Where a frame's time goes, vkphong beside glmark2, for one of glmark2's models
# (docs/peers.md, "Breakdown"): interleaved rounds of
#   clear     an empty 1920x1080 frame: vkphong bench of a scene without meshes,
#             --render-area whole (RGBA32F + D32); glmark2's `clear` benchmark (RGBA8 + depth 32)
#   geometry  the model's frame at 64x48 (every triangle transformed and set up, ~0.15 % of the
#             pixels): vkphong bench --size 64x48, glmark2 -s 64x48 (Gouraud)
#   Gouraud, Phong at 1920x1080 (the peer table's frames)
# and prints per quantity the median over rounds (ms). The fragment shell is
# Gouraud - geometry - clear (a shader that writes an interpolated colour); the
# lighting per fragment is (Phong - Gouraud) / fs_invocations.
#
#   bash tools/peer-breakdown.sh SCENES_DIR [MODEL] [ROUNDS]
# SCENES_DIR holds MODEL-gouraud.gltf and MODEL-phong.gltf (tools/peer-bench.sh writes them
# to OUTDIR/scenes). Environment: VKPHONG (the binary; else
# $VKPHONG_BUILD_DIR/vkphong, else build/vkphong), DURATION (glmark2 s, 3), FRAMES (30).
set -euo pipefail
cd "$(dirname "$0")/.."
scenes=${1:?usage: tools/peer-breakdown.sh SCENES_DIR [MODEL] [ROUNDS]}
model=${2:-cat}
rounds=${3:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
vk=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}
duration=${DURATION:-3}
frames=${FRAMES:-30}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo '{"asset":{"version":"2.0"},"scenes":[{"nodes":[]}],"scene":0}' > "$tmp/empty.gltf"

vkms() {  # scene shading size [args]: "gpu_median fs_invocations"
  local scene=$1 shading=$2 size=$3; shift 3
  "$vk" bench "$scene" --shading "$shading" --size "$size" --frames "$frames" --no-error --quiet "$@" \
    --json "$tmp/r.json" >/dev/null
  python3 -c "import json; r = json.load(open('$tmp/r.json'))['runs'][0]; print(r['cpu_ms']['median'], r['fs_invocations'])"
}
glms() {  # size benchmark...: FrameTime of each, one per line
  local size=$1; shift
  local b=()
  for x in "$@"; do b+=(-b "$x"); done
  xvfb-run -a -s "-screen 0 1920x1080x24" glmark2 --off-screen -s "$size" "${b[@]}" 2>&1 |
    sed -n 's/.*FrameTime: \([0-9.]*\) ms.*/\1/p'
}

for r in $(seq "$rounds"); do
  echo "round $r: $(uptime)" >&2
  {
    echo "vk clear $(vkms "$tmp/empty.gltf" gouraud 1920x1080 --render-area whole)"
    echo "vk geometry $(vkms "$scenes/$model-gouraud.gltf" gouraud 64x48)"
    echo "vk gouraud $(vkms "$scenes/$model-gouraud.gltf" gouraud 1920x1080)"
    echo "vk phong $(vkms "$scenes/$model-phong.gltf" phong 1920x1080)"
    read -r -d '' c g p < <(glms 1920x1080 "clear:duration=$duration" \
      "shading:shading=gouraud:model=$model:duration=$duration" \
      "shading:shading=phong:model=$model:duration=$duration"; printf '\0') || true
    echo "gl clear $c"
    echo "gl gouraud $g"
    echo "gl phong $p"
    echo "gl geometry $(glms 64x48 "shading:shading=gouraud:model=$model:duration=$duration")"
  } >> "$tmp/all.txt"
done
python3 - "$tmp/all.txt" "$model" <<'EOF'
import statistics, sys
rows = {}
fs = None
for line in open(sys.argv[1]):
    side, what, ms, *rest = line.split()
    rows.setdefault((side, what), []).append(float(ms))
    if side == "vk" and what == "phong":
        fs = int(rest[0])
m = {k: statistics.median(v) for k, v in rows.items()}
print(f"| {sys.argv[2]}, ms (median of {len(rows[('vk', 'clear')])} rounds) | vkphong | glmark2 |")
print("|---|---|---|")
for what in ("clear", "geometry", "gouraud", "phong"):
    print(f"| {what} | {m[('vk', what)]:.2f} | {m[('gl', what)]:.2f} |")
for side in ("vk", "gl"):
    m[(side, "shell")] = m[(side, "gouraud")] - m[(side, "geometry")] - m[(side, "clear")]
print(f"| fragment shell (Gouraud - geometry - clear) | {m[('vk', 'shell')]:.2f} | {m[('gl', 'shell')]:.2f} |")
inc = {s: (m[(s, "phong")] - m[(s, "gouraud")]) * 1e6 / fs for s in ("vk", "gl")}
print(f"| lighting per fragment-light, ns ((Phong - Gouraud) / {fs:,} fs invocations) "
      f"| {inc['vk']:.2f} | {inc['gl']:.2f} |")
print(f"\nincrement ratio vkphong / glmark2: {inc['vk'] / inc['gl']:.2f}")
EOF
