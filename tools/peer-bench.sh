#!/usr/bin/env bash
# vkphong side by side with glmark2 (llvmpipe GL) and vkmark (lavapipe) on
# glmark2's own models, interleaved in rounds in one run; prints the table of
# docs/peers.md (medians, ratio vkphong / faster peer).
#
#   bash tools/peer-bench.sh [ROUNDS] [OUTDIR]        (defaults: 5, build/peers)
#
# Environment: VKPHONG (the binary; else $VKPHONG_BUILD_DIR/vkphong, else build/vkphong), MODELS ("cat asteroid-high bunny"),
# SIZE (1920x1080), DURATION (glmark2/vkmark seconds per benchmark, 5),
# FRAMES (vkphong timed frames, 30), VKPHONG_ARGS (extra bench options, e.g.
# "--color-format rgba16f"; default none).
#
# What each side measures (compare like with like):
#   glmark2 --off-screen: whole frame on the CPU clock, clear + draw + glFinish
#     (its default frame end off screen; RGBA8 colour, 32-bit depth renderbuffers),
#     the mean over DURATION seconds ("FrameTime"); the model spins about Y.
#   vkmark: whole frame incl. present, 1000 / integer FPS.
#   vkphong bench: "cpu" = submit -> fence of the prepared frame (clear by the render
#     pass + draw; RGBA32F colour, D32 depth), median of FRAMES; "gpu" = the
#     timestamps around the draws only (no clear). The ratio uses cpu.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
out=${2:-build/peers}
root=$(cd "$(dirname "$0")/.." && pwd)
vkphong=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}
models=${MODELS:-cat asteroid-high bunny}
size=${SIZE:-1920x1080}
duration=${DURATION:-5}
frames=${FRAMES:-30}
read -r -a extra <<< "${VKPHONG_ARGS:-}"

die() { echo "peer-bench: error: $*" >&2; exit 1; }
[ -x "$vkphong" ] || die "$vkphong not found (build first, or set VKPHONG)"
case "$rounds" in ''|*[!0-9]*|0) die "ROUNDS must be a positive integer, got '$rounds'";; esac

# The peers and the converter, installed only when missing (Debian 12 names).
need=(glmark2-x11 glmark2-data assimp-utils xvfb xauth)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "peer-bench: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# vkmark is not packaged in Debian 12 (bookworm); use it when some later release has it.
have_vkmark=0
if command -v vkmark >/dev/null; then
  have_vkmark=1
elif apt-cache policy vkmark 2>/dev/null | grep -q 'Candidate: [0-9]'; then
  DEBIAN_FRONTEND=noninteractive ${sudo:-} apt-get install -y -qq vkmark >/dev/null && have_vkmark=1
fi
[ $have_vkmark = 1 ] || echo "peer-bench: vkmark is not available on this system (not in Debian 12): its column stays empty" >&2

# glmark2's models -> glTF with glmark2's camera, light and material (tools/peer_bench.py).
data=/usr/share/glmark2/models
mkdir -p "$out/scenes" "$out/results"
rm -f "$out"/results/*
for m in $models; do
  src=$(ls "$data/$m".3ds "$data/$m".obj 2>/dev/null | head -1) || true
  [ -n "$src" ] || die "no glmark2 model '$m' in $data"
  [ -s "$out/scenes/$m.glb" ] || assimp export "$src" "$out/scenes/$m.glb" >/dev/null || die "assimp export $src failed"
  python3 tools/peer_bench.py scene "$out/scenes/$m.glb" "$out/scenes" "$m" >&2
done

# Interleaved: every round runs every program on every model once.
for r in $(seq "$rounds"); do
  for m in $models; do
    echo "peer-bench: round $r/$rounds, $m, $(uptime)" >&2
    uptime > "$out/results/uptime-r$r-$m.log"   # the shared machine's load, kept with the results
    xvfb-run -a -s "-screen 0 ${size}x24" glmark2 --off-screen -s "$size" \
      -b "shading:shading=gouraud:model=$m:duration=$duration" \
      -b "shading:shading=phong:model=$m:duration=$duration" \
      > "$out/results/glmark2-r$r-$m.txt" 2>&1 || die "glmark2 failed (see $out/results/glmark2-r$r-$m.txt)"
    for s in gouraud phong; do
      # As built (glTF files in the vertex-cache order), then in the file's order.
      for order in "" --no-vertex-cache; do
        "$vkphong" bench "$out/scenes/$m-$s.gltf" --shading "$s" --size "$size" --frames "$frames" \
          --no-error --quiet $order "${extra[@]}" --json "$out/results/vkphong-r$r-$m-$s${order:+-file}.json" >/dev/null
      done
    done
    # vkmark's shading scene has no model option in its releases: the cat only.
    if [ $have_vkmark = 1 ] && [ "$m" = cat ]; then
      vkmark --winsys headless -s "$size" -b "shading:shading=gouraud:duration=$duration" \
        -b "shading:shading=phong:duration=$duration" > "$out/results/vkmark-r$r-$m.txt" 2>&1 ||
        echo "peer-bench: vkmark failed (see $out/results/vkmark-r$r-$m.txt)" >&2
    fi
  done
done
echo "peer-bench: done, $(uptime)" >&2
python3 tools/peer_bench.py report "$out/results"
