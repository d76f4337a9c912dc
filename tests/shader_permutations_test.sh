#!/usr/bin/env bash
# The shaders CMakeLists.txt compiles once for several permutations
# (SHADER_READS_NEITHER, _AOV_ONLY, _PRECISION_ONLY): for each shader, one of
# its shared permutations (the last listed, the farthest from the compiled one)
# is compiled with its own macros and must be the same SPIR-V as the array the
# permutations share. A shader that starts reading a macro fails here until it
# leaves those lists.
# usage: shader_permutations_test.sh SOURCE_DIR SHADER_OUT
set -u
SRC=$1 OUT=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; exit 1; }
list=$OUT/shared_permutations.txt
[ -s "$list" ] || die "$list is missing or empty"
checked=0
for src in $(awk '{print $1}' "$list" | sort -u); do
  read -r _ var precision aov < <(grep "^$src " "$list" | tail -1)
  defines=(-DVKPHONG_PRECISION="$precision")
  [ "$aov" = 1 ] && defines+=(-DVKPHONG_AOV)
  glslangValidator -V --target-env vulkan1.3 --quiet "${defines[@]}" -I"$OUT" --vn spv_"$var" -o "$TMP/x.spv.h" \
    "$SRC/$src" >/dev/null || die "glslang failed on $src fp$precision aov $aov"
  cmp -s "$TMP/x.spv.h" "$OUT/$var.spv.h" || die "$src at fp$precision aov $aov is not the SPIR-V of $var it shares"
  checked=$((checked + 1))
done
echo "ok: $checked shaders' shared permutations are the SPIR-V they share"
