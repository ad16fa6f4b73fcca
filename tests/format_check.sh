#!/usr/bin/env bash
# The C++ sources keep the layout of .clang-format: lists every file clang-format would change and
# exits 1 when there is one (fix: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i). Skipped
# (77) without clang-format or outside a git checkout (the tests' container has no .git).
set -uo pipefail
cd "$1" || exit 1
command -v clang-format >/dev/null || { echo "skipped: clang-format is not installed"; exit 77; }
git rev-parse --git-dir >/dev/null 2>&1 || { echo "skipped: not a git checkout"; exit 77; }
bad=()
while IFS= read -r f; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.hpp')
if [ ${#bad[@]} -gt 0 ]; then
  printf 'not formatted with .clang-format: %s\n' "${bad[@]}"
  echo "fix: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i"
  exit 1
fi
echo "every C++ source keeps .clang-format's layout"
