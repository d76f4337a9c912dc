#!/usr/bin/env bash
# The machine code lavapipe runs for a scene's shaders, counted: x86
# instructions of the fragment shader (llvmpipe's fs_variant_*, one 4x4 block
# in two 8-wide halves) and of the vertex shader (draw_llvm_vs_variant), and
# the 8-lane gathers in the fragment shader (each uniform-buffer or
# push-constant dword a fragment shader loads is one on Mesa 22.3: 2 x 4
# vpinsrd, ~18 instructions). llvmpipe stores each compiled shader as an ELF
# object in the Mesa shader cache; a fresh MESA_SHADER_CACHE_DIR per run holds
# exactly this scene's.
#
#   tools/compiled-shaders.sh SCENE SHADING [OUT_DIR]    (vkphong: VKPHONG, else $VKPHONG_BUILD_DIR/vkphong, else build/vkphong; SIZE, 1920x1080:
#     the specialisation depends on the image size)
#   tools/compiled-shaders.sh --glmark2 MODEL SHADING [OUT_DIR]
# OUT_DIR keeps the disassembly (fs.s, vs.s). Needs zstd and objdump.
set -euo pipefail
cd "$(dirname "$0")/.."
die() { echo "compiled-shaders: error: $*" >&2; exit 1; }
command -v zstd >/dev/null || die "zstd not found (apt-get install zstd)"
cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
if [ "${1:-}" = --glmark2 ]; then
  model=${2:?usage: --glmark2 MODEL SHADING}; shading=${3:?usage: --glmark2 MODEL SHADING}; out=${4:-$cache/out}
  MESA_SHADER_CACHE_DIR=$cache xvfb-run -a -s "-screen 0 640x480x24" glmark2 --off-screen -s 64x48 \
    -b "shading:shading=$shading:model=$model:duration=0.3" >/dev/null 2>&1 || die "glmark2 failed"
else
  scene=${1:?usage: tools/compiled-shaders.sh SCENE SHADING [OUT_DIR]}; shading=${2:?SHADING}; out=${3:-$cache/out}
  MESA_SHADER_CACHE_DIR=$cache VKPHONG_NO_REEXEC=1 "${VKPHONG:-${VKPHONG_BUILD_DIR:-build}/vkphong}" bench "$scene" --shading "$shading" \
    --size "${SIZE:-1920x1080}" --frames 1 --warmup 0 --no-error --quiet >/dev/null || die "vkphong bench failed"
fi
mkdir -p "$out"
# A cache entry: a header up to the "llvmpipe" driver id and its padding, 8 bytes
# (CRC, size), then the zstd-compressed object.
for f in "$cache"/mesa_shader_cache/*/*; do
  tail -c +73 "$f" | zstd -d -q -o "$cache/x.o" -f 2>/dev/null || continue
  syms=$(nm "$cache/x.o" 2>/dev/null) || continue
  case "$syms" in
    *fs_variant*) objdump -d --no-show-raw-insn "$cache/x.o" > "$out/fs.s" ;;
    *draw_llvm_vs_variant*) objdump -d --no-show-raw-insn "$cache/x.o" > "$out/vs.s" ;;
  esac
done
[ -s "$out/fs.s" ] || die "no fragment shader in the cache (is the Mesa shader cache disabled?)"
count() { grep -cP '^\s+[0-9a-f]+:\t' "$1"; }
gathers=$(( $(grep -c 'vpinsrd \$0x3' "$out/fs.s" || true) / 2 ))
echo "fragment $(count "$out/fs.s") instructions, $gathers gathers; vertex $( [ -s "$out/vs.s" ] && count "$out/vs.s" || echo -) instructions"
