#!/usr/bin/env bash
# Formats (or checks) C++ with clang-format and the repository's .clang-format. The whole tree was formatted
# once (issue 13), so CI checks every file (--all --check); without --all only what changed since a base
# commit is touched.
#   bash scripts/format.sh [--check] [--all | --whole-files] [BASE]
#     BASE           default: the merge base of HEAD with origin/main, or with main when there is no origin
#     --check        change nothing; print what clang-format would change and exit 1 if anything
#     --all          every tracked *.cpp and *.h (and untracked new ones), not only the changed ones
#     --whole-files  format every changed file entirely, not only its changed lines
# Changed = differing between BASE and the working tree (committed or not), plus untracked files, which are
# all new. *.cpp and *.h only. Needs clang-format and git-clang-format (Debian package clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."

check=0 whole=0 all=0 base=""
for arg in "$@"; do
  case $arg in
    --check) check=1 ;;
    --all) all=1 ;;
    --whole-files) whole=1 ;;
    -*) echo "format: unknown option $arg (usage: scripts/format.sh [--check] [--all | --whole-files] [BASE])" >&2; exit 2 ;;
    *) [[ -z $base ]] || { echo "format: one BASE only, not $base and $arg" >&2; exit 2; }; base=$arg ;;
  esac
done
for tool in clang-format git-clang-format; do
  command -v $tool >/dev/null || { echo "format: $tool is missing: apt-get install clang-format" >&2; exit 2; }
done
if ((all)); then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h'; git ls-files --others --exclude-standard -- '*.cpp' '*.h')
  if ((check)); then
    status=0
    for f in "${files[@]}"; do
      if ! clang-format --style=file "$f" | diff -u --label "$f" --label "$f (formatted)" "$f" -; then status=1; fi
    done
    ((status)) && echo "format: the changes above are what scripts/format.sh --all would make" >&2 \
      || echo "format: clean (${#files[@]} files)"
    exit $status
  fi
  clang-format --style=file -i "${files[@]}"
  exit 0
fi
if [[ -z $base ]]; then
  upstream=main
  git rev-parse -q --verify origin/main >/dev/null && upstream=origin/main
  base=$(git merge-base HEAD "$upstream") || { echo "format: no merge base of HEAD and $upstream" >&2; exit 2; }
fi
git rev-parse -q --verify "$base^{commit}" >/dev/null || { echo "format: $base is not a commit" >&2; exit 2; }

mapfile -t changed < <(git diff --name-only --diff-filter=ACMR "$base" -- '*.cpp' '*.h')
mapfile -t untracked < <(git ls-files --others --exclude-standard -- '*.cpp' '*.h')
if ((${#changed[@]} + ${#untracked[@]} == 0)); then
  echo "format: no C++ changed since $(git rev-parse --short "$base")"
  exit 0
fi

# Whole files: the untracked ones always, the changed ones with --whole-files.
whole_files=("${untracked[@]}")
((whole)) && whole_files+=("${changed[@]}")
status=0
if ((${#whole_files[@]})); then
  if ((check)); then
    for f in "${whole_files[@]}"; do
      if ! clang-format --style=file "$f" | diff -u --label "$f" --label "$f (formatted)" "$f" -; then status=1; fi
    done
  else
    clang-format --style=file -i "${whole_files[@]}"
  fi
fi
# Changed lines only: git-clang-format formats the lines that differ from BASE.
if ((!whole && ${#changed[@]})); then
  if ((check)); then
    out=$(git clang-format --style=file --extensions cpp,h --diff "$base" -- "${changed[@]}")
    if [[ -n $out && $out != "no modified files to format" && $out != *"did not modify any files"* ]]; then
      echo "$out"
      status=1
    fi
  else
    # --force: also files with unstaged changes (what it formats is the working tree itself, so nothing is lost).
    git clang-format --style=file --extensions cpp,h --force "$base" -- "${changed[@]}" >/dev/null
  fi
fi
if ((check)); then
  ((status)) && echo "format: the changes above are what scripts/format.sh would make" >&2 || echo "format: clean"
fi
exit $status
