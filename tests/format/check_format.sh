#!/usr/bin/env bash
# Fails when a C++ file of the tree differs from what clang-format makes of it (.clang-format at
# the root). Fix with: clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
root="$1"
cd "$root"
formatter="$(command -v clang-format-14 || command -v clang-format || true)"
if [ -z "$formatter" ]; then
  echo "clang-format is not installed (scripts/setup.sh deps installs it)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp')
else
  mapfile -t files < <(find core ui app bench tests -name '*.cpp' -o -name '*.hpp' | sort)
fi
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if ! "$formatter" --dry-run --Werror "$f" > /dev/null 2>&1; then bad+=("$f"); fi
done
if [ "${#bad[@]}" -gt 0 ]; then
  echo "not formatted (${#bad[@]} of ${#files[@]} files): ${bad[*]}" >&2
  echo "run: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "formatted: ${#files[@]} files"
