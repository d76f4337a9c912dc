#!/usr/bin/env bash
# cmake/write_build_info.cmake, which names the commit in `vkphong --version`:
# from a git checkout, its HEAD; from a tarball (no .git), none, even when the
# tarball is unpacked inside another repository; -DVKPHONG_GIT_COMMIT wins.
# usage: build_info_test.sh SOURCE_DIR
set -u
SRC=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; exit 1; }
info() {  # info SOURCE_DIR [OVERRIDE]: the commit the header names
  rm -f "$TMP/h"
  cmake -DSOURCE_DIR="$1" -DOUT="$TMP/h" -DGIT="$(command -v git)" -DOVERRIDE="${2:-}" -P "$SRC/cmake/write_build_info.cmake" ||
    die "the script failed for $1"
  sed -n 's/^#define VKPHONG_GIT_COMMIT "\(.*\)"$/\1/p' "$TMP/h"
}
if git -C "$SRC" rev-parse HEAD >/dev/null 2>&1 && [ "$(cd "$(git -C "$SRC" rev-parse --show-toplevel)" && pwd -P)" = "$(cd "$SRC" && pwd -P)" ]; then
  [ "$(info "$SRC")" = "$(git -C "$SRC" rev-parse HEAD)" ] || die "a checkout: not its HEAD"
  echo "ok: a checkout names its HEAD"
fi
# A "tarball" unpacked inside some other repository must not take that repository's commit.
git init -q "$TMP/repo" && mkdir "$TMP/repo/unpacked" &&
  git -C "$TMP/repo" -c user.name=t -c user.email=t@t commit -q --allow-empty -m x || die "git init"
[ -n "$(info "$TMP/repo")" ] || die "a fresh repository names no commit"
[ -z "$(info "$TMP/repo/unpacked")" ] || die "a tree unpacked inside another repository took its commit"
mkdir "$TMP/tarball"
[ -z "$(info "$TMP/tarball")" ] || die "a tree without .git names a commit"
[ "$(info "$TMP/tarball" 0123abc)" = 0123abc ] || die "VKPHONG_GIT_COMMIT is not used"
echo "ok: a tree without .git names none, also unpacked inside another repository; VKPHONG_GIT_COMMIT overrides"
