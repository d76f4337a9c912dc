#!/bin/bash
# Whether a change keeps the shaders of an untextured scene as lean as another
# checkout's: each shader specialised for such a scene (one directional light,
# a Blinn highlight, every other switch of build/shaders/specialization.glsl off,
# every id from 0 to 30 set; 20, flat constants, on: it only changes phong_flat.*), folded and optimised by spirv-opt, counted in
# SPIR-V instructions. lavapipe folds the same constants (NIR) at pipeline
# creation; spirv-opt only stands in for it (it does not fold x * 1.0, say).
#   tools/lean-shaders.sh OTHER_CHECKOUT [THIS_CHECKOUT]
# Each checkout built in its build/ (shaders/light_types.glsl is generated there).
set -euo pipefail
other=${1:?usage: tools/lean-shaders.sh OTHER_CHECKOUT [THIS_CHECKOUT]}
this=${2:-$(cd "$(dirname "$0")/.." && pwd)}
spec="0:false 1:1 2:0 3:0 4:false 5:false 6:false 7:false 8:false 9:true 10:false 11:false 12:false 13:false 14:false 15:false 16:false 17:false 18:false 19:false 20:true 21:false 22:false 23:false 24:false 25:false 26:false 27:false 28:false 29:false 30:false"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() {  # checkout, shader ("-": not in that checkout)
  [[ -f "$1/shaders/$2" ]] || { echo -; return; }
  glslangValidator -V --target-env vulkan1.3 -I"$1/shaders" -I"$1/build/shaders" "$1/shaders/$2" -o "$tmp/a.spv" >/dev/null
  spirv-opt --set-spec-const-default-value "$spec" "$tmp/a.spv" -o "$tmp/b.spv" 2>/dev/null
  spirv-opt --freeze-spec-const --fold-spec-const-op-composite -O "$tmp/b.spv" -o "$tmp/c.spv"
  spirv-dis "$tmp/c.spv" | sed -n '/OpFunction /,/OpFunctionEnd/p' | wc -l
}
printf '%-30s %8s %8s\n' shader other this
for s in phong.vert phong.frag phong_flat.vert phong_flat.frag flat.vert flat.geom flat.frag gouraud.vert gouraud.frag hybrid.vert hybrid.geom hybrid.frag \
         fast_phong.geom fast_phong.frag reduced_normals_gbuffer.frag; do
  printf '%-30s %8s %8s\n' "$s" "$(count "$other" "$s")" "$(count "$this" "$s")"
done
