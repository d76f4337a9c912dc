#!/usr/bin/env bash
# The build's SPIR-V (tools/spirv_batch.cpp, every permutation in one process)
# against glslangValidator's:
# - each shader's first compiled permutation (spirv_manifest.txt) is the SPIR-V
#   glslangValidator -V --target-env vulkan1.3 writes for the same macros;
# - the shaders CMakeLists.txt compiles once for several permutations
#   (SHADER_READS_NEITHER, _AOV_ONLY, _PRECISION_ONLY): for each, one of its
#   shared permutations (the last listed, the farthest from the compiled one) is
#   compiled with its own macros and must be the SPIR-V the permutations share.
#   A shader that starts reading a macro fails here until it leaves those lists.
# usage: shader_permutations_test.sh SOURCE_DIR SHADER_OUT
set -u
SRC=$1 OUT=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; exit 1; }
# same_spirv SOURCE PRECISION AOV SPV: glslangValidator's SPIR-V of SOURCE is SPV's bytes.
same_spirv() {
  local defines=(-DVKPHONG_PRECISION="$2")
  [ "$3" = 1 ] && defines+=(-DVKPHONG_AOV)
  glslangValidator -V --target-env vulkan1.3 --quiet "${defines[@]}" -I"$OUT" -o "$TMP/x.spv" "$1" >/dev/null ||
    die "glslang failed on $1 fp$2 aov $3"
  cmp -s "$TMP/x.spv" "$4"
}
manifest=$OUT/spirv_manifest.txt list=$OUT/shared_permutations.txt
[ -s "$manifest" ] || die "$manifest is missing or empty"
[ -s "$list" ] || die "$list is missing or empty"
compiled=0
for src in $(awk '{print $4}' "$manifest" | sort -u); do
  read -r spv precision aov _ < <(awk -v s="$src" '$4 == s' "$manifest" | head -1)
  same_spirv "$src" "$precision" "$aov" "$spv" || die "$spv is not glslangValidator's SPIR-V of $src"
  compiled=$((compiled + 1))
done
shared=0
for src in $(awk '{print $1}' "$list" | sort -u); do
  read -r _ var precision aov < <(grep "^$src " "$list" | tail -1)
  same_spirv "$SRC/$src" "$precision" "$aov" "$OUT/$var.spv" ||
    die "$src at fp$precision aov $aov is not the SPIR-V of $var it shares"
  shared=$((shared + 1))
done
echo "ok: $compiled shaders' SPIR-V is glslangValidator's; $shared shaders' shared permutations are the SPIR-V they share"
