#!/usr/bin/env bash
# cmake --install and cpack -G DEB (cmake/packaging.cmake) as a user gets
# them: the install tree's files (executable, scenes, docs, man page, bash
# completion); a render from the installed copy, in an unrelated folder, that
# opens nothing in the source or build tree (strace); the .deb's contents and
# Depends (Debian package names of runtime libraries only, installable per
# `apt-get install --simulate`), and a render from the unpacked .deb.
# usage: install_test.sh BUILD_DIR SOURCE_DIR
# Exit 0: passed; 1: failed; 77: no Vulkan device.
set -u
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
TMP=$(mktemp -d)
source "$(dirname "$0")/no_device.sh"
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; [ -s "$TMP/err" ] && sed 's/^/  /' "$TMP/err" | tail -5 >&2; exit 1; }
export XDG_CACHE_HOME=$TMP/cache

cmake --install "$BUILD" --prefix "$TMP/prefix" >"$TMP/err" 2>&1 || die "cmake --install"
P=$TMP/prefix
for f in bin/vkphong share/vkphong/scenes/default.gltf share/vkphong/scenes/every_term.gltf share/doc/vkphong/README.md \
         share/doc/vkphong/docs/regression.md share/doc/vkphong/docs/scene-format.md \
         share/bash-completion/completions/vkphong; do
  [ -s "$P/$f" ] || die "the install tree has no $f"
done
if command -v help2man >/dev/null; then
  [ -s "$P/share/man/man1/vkphong.1.gz" ] || die "help2man is installed but the install tree has no man page"
  zcat "$P/share/man/man1/vkphong.1.gz" >"$TMP/vkphong.1"
  for s in '^\.SH NAME' '^\.SH "COMMAND: RENDER"' '^\.SH "COMMAND: REGRESS"' 'fast\\-phong' 'CI_NODE_INDEX'; do
    grep -q "$s" "$TMP/vkphong.1" || die "the man page lacks $s"
  done
  man_note="man page (every subcommand's options)"
else
  man_note="no man page check (help2man not installed: tools/setup.sh test installs it)"
fi
cmp -s "$P/share/bash-completion/completions/vkphong" <("$P/bin/vkphong" --completion bash) ||
  die "the installed completion is not the installed binary's"
echo "ok: install tree: executable, 4 scenes, docs, completion; $man_note"

mkdir "$TMP/elsewhere"
render() {  # render BINARY SCENE: in an unrelated folder; sets $status
  (cd "$TMP/elsewhere" && "$@" -o out.exr --size 128x96 --png out.png) >"$TMP/err" 2>&1
  status=$?
}
render "$P/bin/vkphong" render "$P/share/vkphong/scenes/default.gltf"
if [ $status -ne 0 ]; then skip_if_no_device "$TMP/err"; fi
[ $status -eq 0 ] && [ -s "$TMP/elsewhere/out.exr" ] || die "render from the install tree"
if command -v strace >/dev/null; then
  rm -f "$TMP/elsewhere/out.exr"
  (cd "$TMP/elsewhere" && strace -f -qq -e trace=%file -o "$TMP/strace" "$P/bin/vkphong" render \
     "$P/share/vkphong/scenes/default.gltf" -o out.exr --size 64x48) >"$TMP/err" 2>&1 || die "render under strace"
  grep -qF "$P/share/vkphong/scenes/default.gltf" "$TMP/strace" || die "strace did not see the scene opened"
  if grep -F -e "\"$SRC/" -e "\"$BUILD/" "$TMP/strace" >"$TMP/leaks"; then
    die "the installed vkphong opens the source or build tree: $(head -3 "$TMP/leaks")"
  fi
  strace_note="; under strace it touches no path in $SRC or $BUILD (SPIR-V embedded)"
else
  strace_note=" (no strace: not checked that it reads nothing from the source tree)"
fi
echo "ok: render from the install tree in another folder$strace_note"
"$P/bin/vkphong" --version >"$TMP/version" || die "--version"
grep -q "^vkphong [0-9]" "$TMP/version" && grep -q "^commit: " "$TMP/version" && grep -q "^Vulkan device: " "$TMP/version" ||
  die "--version: $(cat "$TMP/version")"

# The .deb.
command -v dpkg-shlibdeps >/dev/null || { echo "SKIP: no dpkg-shlibdeps (dpkg-dev) for cpack -G DEB"; exit 0; }
(cd "$TMP" && cpack -G DEB -B "$TMP/deb" --config "$BUILD/CPackConfig.cmake") >"$TMP/err" 2>&1 || die "cpack -G DEB"
deb=$(ls "$TMP"/deb/vkphong_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || die "cpack made no vkphong_*.deb"
dpkg-deb --contents "$deb" | awk '{print $6}' >"$TMP/contents"
for f in ./usr/bin/vkphong ./usr/share/vkphong/scenes/default.gltf ./usr/share/doc/vkphong/README.md \
         ./usr/share/bash-completion/completions/vkphong; do
  grep -qx -- "$f" "$TMP/contents" || die "the .deb has no $f"
done
if command -v help2man >/dev/null; then grep -qx ./usr/share/man/man1/vkphong.1.gz "$TMP/contents" || die "the .deb has no man page"; fi
depends=$(dpkg-deb --field "$deb" Depends)
echo "Depends: $depends"
names=$(tr ',|' '\n\n' <<<"$depends" | sed 's/(.*)//; s/ //g' | grep -v '^$')
for lib in libc6 libstdc++6 libvulkan1 libopenexr-3-1-30; do
  grep -qxF "$lib" <<<"$names" || die "Depends lacks $lib"
done
grep -qF "mesa-vulkan-drivers | vulkan-icd" <<<"$depends" || die "Depends lacks a Vulkan driver"
for p in $names; do
  case $p in *-dev|*gtest*|chromium*|clang*|openimageio*|python3*|cmake|glslang*) die "Depends has a build or test package: $p" ;; esac
  [ "$p" = vulkan-icd ] || dpkg-query -W "$p" >/dev/null 2>&1 || apt-cache show "$p" >/dev/null 2>&1 ||
    die "Depends names $p, which is not a Debian package here"
done
apt-get install --simulate -qq "$deb" >"$TMP/err" 2>&1 || die "apt-get install --simulate $deb"
echo "ok: $(basename "$deb"): contents, Depends runtime libraries only, apt-installable (simulated)"
mkdir "$TMP/root"
dpkg -x "$deb" "$TMP/root"
rm -f "$TMP/elsewhere/out.exr"
render "$TMP/root/usr/bin/vkphong" render "$TMP/root/usr/share/vkphong/scenes/default.gltf"
[ $status -eq 0 ] && [ -s "$TMP/elsewhere/out.exr" ] || die "render from the unpacked .deb"
echo "ok: render from the unpacked .deb"
