#!/usr/bin/env bash
# check_format.sh ROOT: every C++ file git tracks is as .clang-format formats it. Exit 77 (ctest:
# Skipped) when this cannot be judged: no git checkout, or a clang-format other than Debian 12's
# 14, whose output the tree is formatted with (other versions place some breaks differently).
set -u
root=$1
cd "$root" || exit 2
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "SKIPPED: $root is not a git checkout"; exit 77; }
version=$(clang-format --version | sed -n 's/.*version \([0-9]*\)\..*/\1/p')
[ "$version" = 14 ] || { echo "SKIPPED: clang-format $version found; the tree is formatted with 14 (Debian 12)"; exit 77; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.c')
bad=$(clang-format --dry-run "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning:.*/\1/p' | sort -u)
if [ -n "$bad" ]; then
  echo "not formatted (run: clang-format -i FILE):"
  echo "$bad" | sed 's/^/  /'
  exit 1
fi
echo "${#files[@]} files formatted as .clang-format says"
