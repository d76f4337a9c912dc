#!/usr/bin/env bash
# Builds the loader's libFuzzer target with clang (ASan + UBSan) in build-fuzz/
# and runs it for SECONDS (default 60) over a seed corpus: tests/fuzz/corpus/,
# scenes/*.gltf and, when present, the shared test assets. New inputs go to
# build-fuzz/corpus/ (kept between runs); a crash, leak, timeout (10 s) or
# memory blow-up (2 GiB) is written to build-fuzz/findings/ and fails the run.
# Copy each finding to tests/fuzz/crashes/ (the crash_replay test loads them).
# Usage: tools/fuzz.sh [SECONDS] [extra libFuzzer flags...]   (VKPHONG_FUZZ_JOBS=N for parallel workers)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-60}
shift || true
bash "$root/tools/setup.sh" sanitize
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null

seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds" "$build/corpus" "$build/findings"
cp "$root"/tests/fuzz/corpus/* "$root"/scenes/*.gltf "$seeds"/
cp "$root"/tests/fuzz/crashes/* "$seeds"/ 2>/dev/null || true
assets=${VKPHONG_ASSETS:-$root/../shared/assets}
[ -d "$assets" ] && find "$assets" \( -name '*.gltf' -o -name '*.glb' \) -size -200k -exec cp {} "$seeds"/ \; 2>/dev/null || true

jobs=${VKPHONG_FUZZ_JOBS:-1}
extra=()
[ "$jobs" -gt 1 ] && extra+=(-jobs="$jobs" -workers="$jobs")
echo "fuzz: $seconds s over $(ls "$seeds" | wc -l) seeds + $(ls "$build/corpus" | wc -l) kept inputs" >&2
cd "$build"
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ./loader_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
    -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$build/findings/" -print_final_stats=1 \
    "${extra[@]}" "$@" "$build/corpus" "$seeds"
