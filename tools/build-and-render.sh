#!/usr/bin/env bash
# The README's first command: install the render job's packages (no test
# tools), build only the vkphong executable, then render the shipped default
# scene (the lecture's 15 spheres) to default.exr and a PNG preview default.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_BUILD_DIR:-$root/build}
bash "$root/tools/build.sh" render vkphong
"$build/vkphong" render "$root/scenes/default.gltf" -o default.exr --png default.png "$@"
echo "wrote default.exr and default.png"
