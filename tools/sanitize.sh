#!/usr/bin/env bash
# Builds the tests with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-asan/ (or $VKPHONG_ASAN_BUILD_DIR) and runs them with ctest. Any ASan
# report or UB (-fno-sanitize-recover=undefined: the first one aborts) fails.
#   unit tests (no device): leak checking on (detect_leaks=1).
#   device tests (label "device", lavapipe): detect_leaks=0. Mesa's lavapipe
#     and its LLVM keep allocations for the life of the process (compiled
#     shader caches, LLVM's global state) that LeakSanitizer reports at exit;
#     they are not ours, and suppressing them by name would hide ours too.
#     Every other ASan/UBSan check stays on. docs/robustness.md has the details.
# Left out (they run in the normal ctest; under ASan they would take CI past its
# time budget): the end-to-end image-tooling scripts regress, regress_sensitivity,
# report_chromium and diff_vs_idiff (the comparison code they drive is in
# vkphong_compare_tests, which runs here); completion (bash completion against
# every --help); ExtremesTest (shader numerics at every precision and model: ASan
# sees only host code, which those renders share). The every-asset test renders
# each file with one model here (VKPHONG_TEST_MODELS), every model in the plain run.
# Usage: tools/sanitize.sh [ctest args...]   (VKPHONG_ASAN_DEVICE=0: unit tests only)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_ASAN_BUILD_DIR:-$root/build-asan}
bash "$root/tools/setup.sh" sanitize
# -g1 (line tables): all ASan/UBSan reports need for file:line, at about half the
# compile time of -g (tinygltf_impl.cpp: 55 s user against 102 s).
flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
# Ninja for a new build folder, as tools/build.sh.
generator=()
[ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null && generator=(-G Ninja)
# Build type "Sanitize" has no flags of its own: CMAKE_CXX_FLAGS is the whole story.
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS="$flags" -DVKPHONG_UNITY_BUILD=ON \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
common=abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
# No device: everything but the "device" label, with leak checking.
# install: cpack and strace of the packaged binary, which the plain build's run covers.
skip='^(regress|regress_sensitivity|report_chromium|diff_vs_idiff|install|completion|ExtremesTest\..*)$'
ASAN_OPTIONS=$common:detect_leaks=1 \
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -LE device -E "$skip" "$@"
if [ "${VKPHONG_ASAN_DEVICE:-1}" != 0 ]; then
  ASAN_OPTIONS=$common:detect_leaks=0 VKPHONG_TEST_MODELS=phong \
    ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -L device -E "$skip" "$@"
fi
