#!/usr/bin/env bash
# The README's second command (and CI's): install the test job's packages,
# build everything, then run every test with ctest. Device tests run on
# lavapipe with the Vulkan validation layer on.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_BUILD_DIR:-$root/build}
bash "$root/tools/build.sh" test
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
