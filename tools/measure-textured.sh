#!/usr/bin/env bash
# Texture-heavy files beside f3d: whole-process wall time, CPU (user + system)
# and peak RSS of `vkphong render FILE --size SIZE` and of f3d's offscreen
# render at the same size (under xvfb-run when there is no display), RUNS
# interleaved rounds, medians (docs/performance.md, "Textured models").
# BEFORE=/path/to/vkphong adds an older build to every round.
# Usage: tools/measure-textured.sh SIZE RUNS FILE.gltf...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${VKPHONG:-${VKPHONG_BUILD_DIR:-$root/build}/vkphong}  # the binary: tools/README.md
size=${1:-} runs=${2:-}
shift 2 || { echo "measure-textured.sh: error: give SIZE RUNS FILE..." >&2; exit 2; }
[ $# -ge 1 ] || { echo "measure-textured.sh: error: give at least one scene file" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
f3d_cmd=()
if command -v f3d >/dev/null; then
  f3d_cmd=(f3d)
  [ -n "${DISPLAY:-}" ] || f3d_cmd=(xvfb-run -a -s "-screen 0 1024x768x24" f3d)
fi
timed() {  # LABEL FILE CMD...: one line "FILE LABEL wall rss_kb cpu"
  local label=$1 file=$2; shift 2
  /usr/bin/time -o "$tmp/t" -f '%e %M %U %S' "$@" >/dev/null 2>&1 || { echo "$file $label failed" >&2; return; }
  read -r wall rss user sys <"$tmp/t"
  echo "$(basename "$file") $label $wall $rss $(echo "$user + $sys" | bc)"
}
for r in $(seq "$runs"); do
  for f in "$@"; do
    [ ${#f3d_cmd[@]} -gt 0 ] && timed f3d "$f" "${f3d_cmd[@]}" "$f" --output "$tmp/f3d.png" --resolution "${size/x/,}"
    [ -n "${BEFORE:-}" ] && timed before "$f" "$BEFORE" render "$f" -o "$tmp/before.exr" --size "$size"
    timed vkphong "$f" "$bin" render "$f" -o "$tmp/after.exr" --size "$size"
  done
done >"$tmp/all"
# Medians per file and tool: wall s, CPU s, peak MB.
awk '{k=$1" "$2; n[k]++; w[k,n[k]]=$3; m[k,n[k]]=$4; c[k,n[k]]=$5; if (!(k in seen)) {seen[k]=1; order[++o]=k}}
  function med(a, k, cnt,   i, j, t, v) { for (i = 1; i <= cnt; i++) v[i] = a[k,i]
    for (i = 1; i <= cnt; i++) for (j = i + 1; j <= cnt; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    return cnt % 2 ? v[(cnt + 1) / 2] : (v[cnt / 2] + v[cnt / 2 + 1]) / 2 }
  END { for (i = 1; i <= o; i++) { k = order[i]
    printf "%s: %.2f s wall, %.2f s CPU, %.0f MB peak (%d runs)\n", k, med(w, k, n[k]), med(c, k, n[k]), med(m, k, n[k]) / 1024, n[k] } }' "$tmp/all"
