#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs
# them: loader_fuzzer (the whole loader) for SECONDS (default 60), then
# image_fuzzer (the PNG/JPEG/WebP decoders alone) for SECONDS/4. Seeds:
# tests/fuzz/corpus/, scenes/*.gltf, what make_seeds writes with the real
# encoders (images, glTF carrying them, Draco, meshopt), the shared test assets
# when present, and any folder in VKPHONG_FUZZ_EXTRA_SEEDS (e.g. the
# glTF-Validator's test/ folder: its .gltf/.glb and images are copied in).
# New inputs go to build-fuzz/corpus/ and build-fuzz/image-corpus/ (kept between
# runs); a crash, leak, timeout (10 s) or memory blow-up (2 GiB) is written to
# build-fuzz/findings/ and fails the run. Copy each loader finding you wrote
# yourself to tests/fuzz/crashes/ (the crash_replay test loads them).
# Usage: tools/fuzz.sh [SECONDS] [extra libFuzzer flags...]   (VKPHONG_FUZZ_JOBS=N for parallel workers)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-60}
shift || true
bash "$root/tools/setup.sh" sanitize
# -g1: line tables are all a finding's stack trace needs (half the compile time of -g).
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null

seeds=$build/seeds
image_seeds=$build/image-seeds
rm -rf "$seeds" "$image_seeds" "$build/generated" && mkdir -p "$seeds" "$image_seeds" "$build/corpus" "$build/image-corpus" "$build/findings"
"$build/make_seeds" "$build/generated"
cp "$build"/generated/gltf/* "$seeds"/
cp "$build"/generated/images/* "$image_seeds"/
cp "$root"/tests/fuzz/corpus/* "$root"/scenes/*.gltf "$seeds"/
cp "$root"/tests/fuzz/crashes/* "$seeds"/ 2>/dev/null || true
assets=${VKPHONG_ASSETS:-$root/../shared/assets}
[ -d "$assets" ] && find "$assets" \( -name '*.gltf' -o -name '*.glb' \) -size -200k -exec cp {} "$seeds"/ \; 2>/dev/null || true
[ -d "$assets" ] && find "$assets" \( -name '*.png' -o -name '*.jpg' -o -name '*.jpeg' -o -name '*.webp' \) -size -200k \
  -exec cp {} "$image_seeds"/ \; 2>/dev/null || true
if [ -n "${VKPHONG_FUZZ_EXTRA_SEEDS:-}" ]; then
  n=0
  while IFS= read -r -d '' f; do
    n=$((n + 1))
    case "$f" in *.gltf|*.glb) cp "$f" "$seeds/extra-$n-$(basename "$f")" ;; *) cp "$f" "$image_seeds/extra-$n-$(basename "$f")" ;; esac
  done < <(find "$VKPHONG_FUZZ_EXTRA_SEEDS" \( -name '*.gltf' -o -name '*.glb' -o -name '*.png' -o -name '*.jpg' -o -name '*.webp' \) -size -200k -print0)
fi

jobs=${VKPHONG_FUZZ_JOBS:-1}
extra=()
[ "$jobs" -gt 1 ] && extra+=(-jobs="$jobs" -workers="$jobs")
echo "fuzz: loader $seconds s over $(ls "$seeds" | wc -l) seeds + $(ls "$build/corpus" | wc -l) kept inputs" >&2
cd "$build"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
./loader_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
  -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$build/findings/" -print_final_stats=1 \
  "${extra[@]}" "$@" "$build/corpus" "$seeds"
image_seconds=$(( seconds / 4 > 0 ? seconds / 4 : 1 ))
echo "fuzz: images $image_seconds s over $(ls "$image_seeds" | wc -l) seeds + $(ls "$build/image-corpus" | wc -l) kept inputs" >&2
./image_fuzzer -max_total_time="$image_seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
  -artifact_prefix="$build/findings/image-" -print_final_stats=1 "${extra[@]}" "$@" "$build/image-corpus" "$image_seeds"
