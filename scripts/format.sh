#!/usr/bin/env bash
# Lays out every C++ source of the repository by its .clang-format.
#
#   scripts/format.sh           rewrite the files that differ
#   scripts/format.sh --check   rewrite nothing; list the files that differ
#                               and exit 1 if there are any
#
# Only git's files are read (build trees and scratch files are not), and
# only with clang-format 14, the one .clang-format is written for: another
# version lays some lines out differently.
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "$0: unknown argument '$1' (use --check or nothing)" >&2; exit 2 ;;
esac

cf=${CLANG_FORMAT:-}
if [[ -z $cf ]]; then
  for c in clang-format-14 clang-format; do
    if command -v "$c" >/dev/null; then cf=$c; break; fi
  done
fi
[[ -n $cf ]] || { echo "$0: clang-format not found (Debian package clang-format)" >&2; exit 2; }
version=$("$cf" --version)
[[ $version == *" 14."* ]] || { echo "$0: $cf is not clang-format 14: $version" >&2; exit 2; }

git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "$0: $(pwd) is not a git work tree" >&2; exit 2; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h')
if ((check == 0)); then
  "$cf" -i -- "${files[@]}"
  exit 0
fi
# (--dry-run -Werror: each difference an error "FILE:LINE:COL: error: …
# [-Wclang-format-violations]". A failure without one is the tool's own — a
# .clang-format it cannot read, say — and is shown, not taken for a pass.)
status=0
out=$("$cf" --dry-run -Werror -- "${files[@]}" 2>&1) || status=$?
mapfile -t bad < <(sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*\[-Wclang-format-violations\]$/\1/p' <<<"$out" | sort -u)
if ((status != 0 && ${#bad[@]} == 0)); then
  echo "$0: $cf failed (status $status):" >&2
  echo "$out" | head -5 >&2
  exit 2
fi
for f in "${bad[@]}"; do
  echo "$f: not laid out as .clang-format says (scripts/format.sh rewrites it)"
done
((${#bad[@]} == 0))
