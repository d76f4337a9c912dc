#!/usr/bin/env bash
# Installs the Debian 12 packages vkphong needs, only those that are missing.
# Idempotent: on a machine that has everything it does nothing and needs no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenexr-dev libimath-dev zlib1g-dev libgtest-dev
  openimageio-tools chromium  # vkphong diff vs idiff; the regress HTML report in a browser (~300 MB)
  clang-14 libclang-rt-14-dev  # tools/fuzz.sh: libFuzzer, ASan, UBSan
  libmeshoptimizer-dev  # vkphong bench --vertex-cache; EXT/KHR_meshopt_compression
  libpng-dev libjpeg62-turbo-dev libwebp-dev libdraco-dev  # the loader's image decoders (PNG, JPEG, WebP) and KHR_draco_mesh_compression
  python3-numpy python3-matplotlib  # tools/bench_fit.py: the cost-model fit and the plots
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "vkphong setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# A fresh machine has no package lists: update once before the first install.
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
