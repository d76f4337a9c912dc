#!/usr/bin/env bash
# Installs what JOB needs (tools/setup.sh JOB), configures build/ (or
# $VKPHONG_BUILD_DIR) and builds; idempotent and incremental.
# usage: tools/build.sh JOB [TARGET...]   JOB: render, test, package, sanitize, all
#   (see tools/setup.sh); no TARGET: every target of the configuration.
# The tests are configured when GoogleTest is installed (the test job installs
# it); the test job requires them (-DVKPHONG_BUILD_TESTS=ON), so CI cannot skip them;
# the package job leaves them out.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_BUILD_DIR:-$root/build}
job=${1:-all}
shift || true
bash "$root/tools/setup.sh" "$job"
config=(-DCMAKE_BUILD_TYPE=Release -DVKPHONG_UNITY_BUILD=ON)  # unity batches: CMakeLists.txt says why
[ "$job" = test ] && config+=(-DVKPHONG_BUILD_TESTS=ON)
[ "$job" = package ] && config+=(-DVKPHONG_BUILD_TESTS=OFF)  # packaging builds only what it installs
# ccache, when installed, makes a rebuild in a fresh clone cost seconds, not minutes.
if command -v ccache >/dev/null; then
  config+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# Ninja for a new build folder (setup.sh's render job installs it): it starts each
# compile as soon as its inputs exist, and spends less CPU than make on its own
# bookkeeping. An existing folder keeps the generator it was configured with.
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  config+=(-G Ninja)
fi
cmake -S "$root" -B "$build" "${config[@]}" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
