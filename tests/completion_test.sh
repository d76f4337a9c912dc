#!/usr/bin/env bash
# The bash completion (`vkphong --completion bash`, installed as
# share/bash-completion/completions/vkphong) against the --help texts, both
# made from the commands' option tables (renderer/cli/option_table.h) by
# different code: every subcommand and every option that a --help names must
# be offered, by running the completion function as bash would; and every
# option it offers must be one the parser accepts (no "unknown option").
# The README's render option table and synopsis against render's table: the
# same options. No device needed.
# usage: completion_test.sh VKPHONG_BINARY [README.md]
set -u
BIN=$1
README=${2:-}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
die() { echo "FAIL: $1" >&2; exit 1; }
"$BIN" --completion bash >"$TMP/completion.bash" || die "vkphong --completion bash failed"
bash -n "$TMP/completion.bash" || die "the completion script is not valid bash"

# complete WORD...: what the completion offers for the last word (COMPREPLY, one a line).
complete_words() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _vkphong; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$TMP/completion.bash" "$@"
}
# help_options TEXT: the options the --help text names: in its usage line and
# in its option lines ("  -o, --output FILE ..."), one a line.
help_options() {
  printf '%s\n' "$1" | grep -E '^(usage:|  -)' | grep -oE '(^|[][ ,|])--?[a-z][a-z0-9-]*' | sed 's/^[][ ,|]//' | sort -u
}

commands=$("$BIN" --help | sed -n '/^commands:/,/^$/p' | grep -oE '^  [a-z]+' | tr -d ' ')
[ -n "$commands" ] || die "no commands in vkphong --help"
offered=$(complete_words vkphong "")
for c in $commands --help --version; do
  grep -qx -- "$c" <<<"$offered" || die "vkphong <TAB> does not offer $c"
done
checked=0
for c in $commands; do
  help=$("$BIN" "$c" --help) || die "vkphong $c --help failed"
  offered=$(complete_words vkphong "$c" -)
  for o in $(help_options "$help"); do
    grep -qx -- "$o" <<<"$offered" || die "vkphong $c -<TAB> does not offer $o (named in vkphong $c --help)"
    checked=$((checked + 1))
  done
  for o in $offered; do
    "$BIN" "$c" "$o" </dev/null >/dev/null 2>"$TMP/err"
    grep -q "unknown option" "$TMP/err" && die "vkphong $c $o: the completion offers an option the parser refuses: $(cat "$TMP/err")"
  done
done
echo "ok: $checked options of $(wc -w <<<"$commands") commands' --help offered by the completion, each accepted by the parser"

# Values: a choice list from --help, and files by the operand's extension.
[ "$(complete_words vkphong render --shading f | tr '\n' ' ')" = "flat fast-phong " ] || die "render --shading f<TAB>: $(complete_words vkphong render --shading f)"
[ "$(complete_words vkphong info --precision fp6 | tr '\n' ' ')" = "fp64 " ] || die "info --precision fp6<TAB> (as for render)"
echo "ok: option values (--shading f -> flat fast-phong; info borrows render's --precision)"

# The README's "Rendering" section: its table rows (| `--name ...` |) and its
# synopsis name exactly render's options, but -o/--output (the synopsis names
# -o) and -h/--help.
if [ -n "$README" ]; then
  render_options=$(complete_words vkphong render - | grep -vxE -- '-o|--output|-h|--help' | sort -u)
  section=$(sed -n '/^## Rendering/,/^## /p' "$README")
  table=$(grep -oE '^\| `--?[a-z][a-z0-9-]*' <<<"$section" | sed 's/^| `//' | sort -u)
  synopsis=$(sed -n '/^vkphong render/,/^```/p' <<<"$section" | grep -oE '\[--?[a-z][a-z0-9-]*|[| ]--[a-z][a-z0-9-]*' |
             sed 's/^[[| ]//' | grep -vx -- '-o' | sort -u)
  [ -n "$table" ] || die "no option table in $README's Rendering section"
  diff <(echo "$render_options") <(echo "$table") >"$TMP/d" ||
    die "README option table (>) against render's option rows (<): $(tr '\n' ' ' <"$TMP/d")"
  diff <(echo "$render_options") <(echo "$synopsis") >"$TMP/d" ||
    die "README synopsis (>) against render's option rows (<): $(tr '\n' ' ' <"$TMP/d")"
  echo "ok: README's render table and synopsis name render's $(wc -l <<<"$render_options") options"
fi
