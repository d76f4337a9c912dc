#!/usr/bin/env bash
# Exact instructions per frame of vkphong's bench, per thread (callgrind): the
# difference of a 12- and a 2-frame run over 10 frames, so that start-up,
# compilation and the readback cancel. "queue" is lavapipe's queue thread
# (its command replay, the clears of the render area, llvmpipe's vertex
# processing, triangle setup and binning), "raster" llvmpipe's raster threads
# summed (rasterisation, the fragment shader, the attachment stores). Unlike
# wall-clock times these do not move with the machine's load; they count
# instructions, not cache misses (a memory-bound clear is one instruction per
# pixel).
#
#   tools/frame-instructions.sh SCENE SHADING [OUT_DIR]   (VKPHONG, else $VKPHONG_BUILD_DIR/vkphong,
#     else build/vkphong; SIZE, 1920x1080; extra bench options in VKPHONG_ARGS)
# OUT_DIR keeps the callgrind files (callgrind_annotate names lavapipe's
# functions by address only: Debian ships it without symbols). ~1 minute on glmark2's cat.
set -euo pipefail
cd "$(dirname "$0")/.."
die() { echo "frame-instructions: error: $*" >&2; exit 1; }
command -v valgrind >/dev/null || die "valgrind not found (apt-get install valgrind)"
scene=${1:?usage: tools/frame-instructions.sh SCENE SHADING [OUT_DIR]}; shading=${2:?SHADING}
vkphong=${VKPHONG:-${VKPHONG_BUILD_DIR:-build}/vkphong}
[ -x "$vkphong" ] || die "$vkphong not found (build first, or set VKPHONG)"
out=${3:-$(mktemp -d)}
mkdir -p "$out"
read -r -a extra <<< "${VKPHONG_ARGS:-}"
# bench re-executes itself with these malloc tunables, which valgrind cannot follow: set them here.
export GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824:glibc.malloc.top_pad=67108864
args=(bench "$scene" --shading "$shading" --size "${SIZE:-1920x1080}" --warmup 0 --no-error --quiet "${extra[@]}")
# One native run first: both measured runs then find the pipelines in Mesa's shader cache alike.
"$vkphong" "${args[@]}" --frames 1 >/dev/null || die "vkphong bench failed"
for f in 2 12; do
  rm -f "$out"/f$f.*
  valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$out/f$f.%p" \
    "$vkphong" "${args[@]}" --frames $f >/dev/null 2>"$out/valgrind-f$f.log" || die "valgrind run failed (see $out/valgrind-f$f.log)"
done
python3 - "$out" <<'PY'
import glob, sys
out = sys.argv[1]
def totals(frames):  # thread number -> instructions; thread 1 is main, 2 the queue thread, then llvmpipe's
    t = {}
    for path in glob.glob(f"{out}/f{frames}.*-*"):
        for line in open(path):
            if line.startswith("totals:"):
                t[int(path.rsplit("-", 1)[1])] = int(line.split()[1])
    return t
a, b = totals(2), totals(12)
per = {k: (b[k] - a.get(k, 0)) / 10 / 1e6 for k in b}
raster = [per[k] for k in sorted(per) if k >= 3 and per[k] > 0.05]
print(f"M instructions per frame: main {per.get(1, 0):.2f}, queue {per.get(2, 0):.2f}, "
      f"raster {sum(raster):.2f} ({' + '.join(f'{r:.2f}' for r in raster)})")
PY
