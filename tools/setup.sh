#!/usr/bin/env bash
# Installs the Debian 12 packages a job needs, only those that are missing.
# usage: tools/setup.sh [JOB...]   (default: all)
#   render    build vkphong and render (the README's first command)
#   test      render + what the test suite uses (the README's second command, CI)
#   package   render + help2man (the man page) and dpkg-dev (cpack -G DEB's dpkg-shlibdeps)
#   sanitize  render + test + clang-14 and its runtime (tools/sanitize.sh, tools/fuzz.sh)
#   all       every set above
# Idempotent: on a machine that has everything it does nothing and needs no network.
set -euo pipefail

render=(
  g++ make cmake ninja-build pkg-config  # not build-essential: its dpkg-dev (2 MB with its deps) is needed only to package
  mesa-vulkan-drivers libvulkan-dev  # lavapipe, the Vulkan loader and headers
  glslang-dev spirv-tools  # glslang's library: GLSL -> SPIR-V at build time (tools/spirv_batch.cpp)
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenexr-dev libimath-dev zlib1g-dev
  libmeshoptimizer-dev  # vkphong bench --vertex-cache; EXT/KHR_meshopt_compression
  libdraco-dev libwebp-dev libpng-dev libjpeg62-turbo-dev  # glTF decoders: Draco meshes, WebP/PNG/JPEG textures
)
test=(
  python3 vulkan-validationlayers vulkan-tools libgtest-dev spirv-tools
  glslang-tools  # glslangValidator: tests/shader_permutations_test.sh checks the build's SPIR-V against it
  openimageio-tools chromium  # vkphong diff vs idiff; the regress HTML report in a browser (~300 MB)
  python3-numpy python3-matplotlib  # tools/bench_fit.py: the cost-model fit and the plots
  python3-yaml  # tests/ci_examples_test.py: docs/regression.md's CI examples parse
  help2man dpkg-dev file strace  # tests/install_test.sh: man page, cpack -G DEB (dpkg-shlibdeps), no reads from the source tree
)
package=(help2man dpkg-dev file)
sanitize=(clang-14 libclang-rt-14-dev)  # tools/fuzz.sh: libFuzzer, ASan, UBSan

jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(all)
packages=()
for job in "${jobs[@]}"; do
  case $job in
    render) packages+=("${render[@]}") ;;
    test) packages+=("${render[@]}" "${test[@]}") ;;
    package) packages+=("${render[@]}" "${package[@]}") ;;
    sanitize) packages+=("${render[@]}" "${test[@]}" "${sanitize[@]}") ;;
    all) packages+=("${render[@]}" "${test[@]}" "${package[@]}" "${sanitize[@]}") ;;
    *) echo "vkphong setup: unknown job \"$job\" (render, test, package, sanitize, all)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
mapfile -t missing < <(printf '%s\n' "${missing[@]}" | sort -u)

echo "vkphong setup (${jobs[*]}): installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# A fresh machine has no package lists: update once, and only when something is missing.
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
