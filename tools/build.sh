#!/usr/bin/env bash
# Installs what is missing (tools/setup.sh), then configures and builds vkphong
# into build/ (or $VKPHONG_BUILD_DIR). Idempotent and incremental.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_BUILD_DIR:-$root/build}
bash "$root/tools/setup.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
